// gesture-daemon operator console: polls /api/state, shows /video.mjpg, sends Hover and Land, lists the recorded flights.
"use strict";
(function () {
  const token = new URLSearchParams(window.location.search).get("token") || "";
  const query = token ? "?token=" + encodeURIComponent(token) : "";
  const headers = token ? { "X-Console-Token": token } : {};
  const $ = (id) => document.getElementById(id);
  let updates = 0;

  const video = $("video");
  video.addEventListener("error", () => {
    $("video-note").textContent = "video unavailable (too many viewers, or the console stopped); retrying";
    setTimeout(() => { video.src = "video.mjpg" + query + (query ? "&" : "?") + "t=" + Date.now(); }, 2000);
  });
  video.addEventListener("load", () => { $("video-note").textContent = ""; });
  video.src = "video.mjpg" + query;

  function text(id, value, cls) {
    const el = $(id);
    el.textContent = value;
    el.className = cls || "";
  }
  function num(x, unit, digits) {
    return x === null || x === undefined ? "-" : x.toFixed(digits) + " " + unit;
  }
  function command(c) {
    if (!c) return "-";
    const who = c.source === "console" ? "console button" : (c.gesture || c.source);
    return c.command + " (" + who + ", " + c.ago_s.toFixed(1) + " s ago)";
  }

  function render(s) {
    updates += 1;
    $("updates").textContent = String(updates);
    const conn = $("conn");
    conn.textContent = "connected";
    conn.className = "pill ok";
    $("phase").textContent = s.phase.replace("_", " ");
    text("gesture", s.gesture || "-");
    const hold = s.hold;
    let pct = 0;
    let holdText = "no steady gesture";
    if (hold) {
      if (hold.command && hold.progress !== null) {
        pct = Math.min(100, Math.round(hold.progress * 100));
        holdText = hold.progress >= 1
          ? hold.gesture + " held " + hold.held_s.toFixed(1) + " s: " + hold.command
          : hold.gesture + " held " + hold.held_s.toFixed(1) + " s, " + hold.command + " in " + hold.remaining_s.toFixed(1) + " s";
      } else {
        holdText = hold.gesture + " held " + hold.held_s.toFixed(1) + " s (no command in this phase)";
      }
    }
    $("hold-bar").style.width = pct + "%";
    $("hold-text").textContent = holdText;
    text("last-accepted", command(s.last_accepted));
    text("last-refused", s.last_refused ? command(s.last_refused) + ": " + s.last_refused.reason : "-",
      s.last_refused ? "warn" : "");
    text("failsafes", s.failsafes.length ? s.failsafe + " (" + s.failsafes.join(", ") + ")" : "none",
      s.failsafes.length ? "alarm" : "");
    text("battery", s.battery_pct === null ? "-" : s.battery_pct + " %", s.battery_pct !== null && s.battery_pct < 25 ? "warn" : "");
    text("altitude", num(s.altitude_m, "m", 2));
    text("distance", num(s.operator_distance_m, "m", 2));
    text("link", s.link.up ? "up" : "DOWN" + (s.link.age_s === null ? "" : " (" + s.link.age_s.toFixed(1) + " s)"), s.link.up ? "" : "alarm");
    text("video-health", s.video.up ? "up, " + s.video.fps.toFixed(1) + " frames/s" : "DOWN", s.video.up ? "" : "alarm");
    const f = s.frames;
    text("frames", f.decoded + " decoded, " + f.classified + " classified; " + f.missing +
      " never arrived, " + f.not_classified + " not classified");
  }

  async function poll() {
    try {
      const r = await fetch("api/state" + query, { cache: "no-store", headers: headers });
      if (r.ok) {
        render(await r.json());
      } else {
        $("conn").textContent = "error " + r.status;
        $("conn").className = "pill bad";
      }
    } catch (e) {
      $("conn").textContent = "offline";
      $("conn").className = "pill bad";
    }
    setTimeout(poll, 200);
  }

  async function send(cmd) {
    const note = $("button-note");
    try {
      const r = await fetch("api/" + cmd, { method: "POST", headers: headers, body: "" });
      note.textContent = r.ok ? cmd + " sent to the state machine" : cmd + " refused by the console: " + r.status;
    } catch (e) {
      note.textContent = cmd + " not sent: " + e;
    }
  }
  async function listFlights() {
    try {
      const r = await fetch("api/flights" + query, { cache: "no-store", headers: headers });
      const flights = r.ok ? (await r.json()).flights : [];
      const list = $("flights");
      list.replaceChildren();
      for (const f of flights) {
        const item = document.createElement("li");
        const link = document.createElement("a");
        link.href = "flights/" + encodeURIComponent(f.name) + query;
        link.target = "_blank";
        link.textContent = f.name;
        item.append(link, " " + f.megabytes.toFixed(1) + " MB" + (f.complete ? "" : " (being recorded or cut short)"));
        list.append(item);
      }
      if (!flights.length) list.innerHTML = '<li class="small">none</li>';
    } catch (e) { /* the list is a convenience: the next try comes */ }
    setTimeout(listFlights, 30000);
  }
  listFlights();
  $("hover").addEventListener("click", () => send("hover"));
  $("land").addEventListener("click", () => send("land"));
  poll();
})();
