"""Model descriptions and their derivation: the one path every model takes.

* :mod:`.description` -- a model as data (feedback channels, delays, saturation, defaults),
  loaded from TOML; the shipped descriptions are the ``*.toml`` files of this folder, the
  paper's model is ``paper.toml``;
* :mod:`.body` -- the mechanics every model shares, (1)-(4) of the paper;
* :mod:`.derivation` -- SymPy from a description: the full model, the characteristic
  function, the D-subdivision, the frequency polynomial, crossing direction, gamma and Delta
  by multiple scales (:mod:`.two_scale`) and by the independent route
  (:mod:`.centre_manifold`).
"""

from derive.models.description import (
    DEFAULT_MODEL,
    Channel,
    DescriptionError,
    ModelDescription,
    check_acceleration_gain,
    load,
    shipped_models,
)

__all__ = ["DEFAULT_MODEL", "Channel", "DescriptionError", "ModelDescription",
           "check_acceleration_gain", "load", "shipped_models"]
