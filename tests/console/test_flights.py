"""The console lists the recorded flights and serves a flight's review, built on first request."""

from __future__ import annotations

from pathlib import Path

import aiohttp
from yarl import URL

from tests.console.conftest import StartConsole
from tests.review.folders import killed_flight


async def test_the_console_lists_flights_and_opens_a_review(
    start_console: StartConsole, tmp_path: Path
) -> None:
    root = tmp_path / "flights"
    writer = killed_flight(root / "20261220T100000Z")
    writer.close({"exit_code": 0})
    (root / "not-a-flight").mkdir()
    r = await start_console(record={"dir": str(root)})
    async with aiohttp.ClientSession() as http:
        async with http.get(r.url + "/api/flights") as resp:
            assert resp.status == 200
            flights = (await resp.json())["flights"]
        assert [(f["name"], f["complete"], f["reviewed"]) for f in flights] == [
            ("20261220T100000Z", True, False)
        ]
        async with http.get(r.url + "/flights/20261220T100000Z") as resp:
            assert resp.status == 200 and resp.content_type == "text/html"
            page = await resp.text()
            # the page's own policy: its inline pictures and style, nothing fetched
            assert resp.headers["Content-Security-Policy"].startswith("default-src 'none'; img-src data:")
        assert "Flight review: 20261220T100000Z" in page and 'id="plot-altitude"' in page
        assert (root / "20261220T100000Z" / "review.html").is_file()
        async with http.get(r.url + "/api/flights") as resp:
            assert (await resp.json())["flights"][0]["reviewed"] is True
        # only a listed flight's review: no other folder, no path out of record.dir
        for name in ("not-a-flight", "..", "%2e%2e", "20261220T100000Z%2f..%2f..", "nowhere"):
            async with http.get(URL(r.url + "/flights/" + name, encoded=True)) as resp:  # sent as written
                assert resp.status == 404, name


async def test_without_a_recorder_the_list_is_empty(start_console: StartConsole) -> None:
    r = await start_console()
    async with aiohttp.ClientSession() as http:
        async with http.get(r.url + "/api/flights") as resp:
            assert (await resp.json()) == {"flights": []}
        async with http.get(r.url + "/") as resp:
            assert 'id="flights"' in await resp.text()
