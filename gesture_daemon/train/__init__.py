"""Training and evaluating the gesture cascades: an opencv_traincascade-compatible HAAR trainer.

Owns:
- ``features``: the Haar feature pool (BASIC / CORE / ALL, traincascade's enumeration order) and
  feature values computed with the detector's own arithmetic (normrect variance normalisation).
- ``boost``: Gentle AdaBoost of regression stumps or depth-k trees for one stage, with weight
  trimming and traincascade's stage rule; the split search runs on 256-bin quantised feature values,
  and every threshold, leaf, score and rate is then computed on the exact float32 values.
- ``samples``: positives from info.dat boxes (cropped like opencv_createsamples), and hard negatives
  mined from bg.txt images by a detector-like scan through the cascade trained so far.
- ``trainer``: the stage loop, resumable from ``OUT.stages/``, writing new-style XML that stock
  ``cv2.CascadeClassifier`` loads; ``gesture-daemon train`` is its command line.
- ``evaluate`` (and ``make_cascades``): measuring the recognizer and regenerating the shipped cascades.

Must not: depend on the daemon (``link``, ``control``, ``sim``) or hold detection-time logic, which
lives in ``gesture_daemon.vision``.
"""
