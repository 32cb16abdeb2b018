"""capillary: liquid-bridge (capillary) force laws for DEM, the paper's Bond-number and
repose-angle predictions, the exact Young-Laplace meniscus and the hollow-cylinder DEM test.

SI units throughout (m, m^3, N/m, rad, kg/m^3, m/s^2; forces in N). Every dimensional
argument is a float or a NumPy array; arrays broadcast like NumPy, the loops run in C++ and
results are numpy.ndarray (a float when every argument is a float). Bad input raises
ValueError naming the parameter, its value and the valid range.

    >>> import capillary
    >>> capillary.predict(0.01)['alpha_deg']
    28.25...
"""
from ._capillary import __version__, force, laws, predict, rupture_criteria, rupture_distance
from . import _capillary

__all__ = ["__version__", "force", "laws", "predict", "rupture_criteria", "rupture_distance"]
if hasattr(_capillary, "meniscus"):
    from ._capillary import Meniscus, meniscus
    __all__ += ["Meniscus", "meniscus"]
if hasattr(_capillary, "repose"):
    from ._capillary import repose
    __all__ += ["repose"]
