"""The paper's backend: five Haar-feature AdaBoost cascades and their verifier.

Owns: the cascade XML model and its numpy evaluator (``model``), the verifier network
(``verifier``) and the cascade recognizer (``recognizer``). Must not: know about the drone or the
landmark backend; it answers through ``vision.detection.Detection`` like every backend.
"""
