"""The flight review: a recorded flight folder as one self-contained HTML page of plots.

``flight_data`` reads the folder (tolerating a flight cut short) into time series and timeline
marks; ``plots`` draws them with matplotlib as inline SVG; ``thumbnails`` takes pictures from the
video at each command; ``page`` puts it all in one page with no reference outside itself.
"""
