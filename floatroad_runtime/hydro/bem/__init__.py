"""Capytaine (BEM) hydrodynamics of the pontoon chain: the optional ``floatroad[bem]`` extra.

Depends on: numpy, scipy, xarray, tqdm, :mod:`floatroad_runtime.hydro.coefficients`; Capytaine
is imported lazily by :mod:`.mesh` and :mod:`.solve` only, so importing this package works
without it. Layers, each using only those above it:

``geometry`` (boxes) -> ``kinematics`` (T, q = T y) -> ``mesh`` (Capytaine body) -> ``cache`` ->
``solve`` (radiation/diffraction sweeps) -> ``radiation_fit`` (Cummins state space) -> ``model``
(reduction, ``bem_set``, ``bem_model``) -> ``io`` (NetCDF, plots).
"""

from floatroad_runtime.hydro.bem.geometry import RoadGeometry
from floatroad_runtime.hydro.bem.io import write_bem_dataset
from floatroad_runtime.hydro.bem.kinematics import dof_names, kinematic_map
from floatroad_runtime.hydro.bem.mesh import MeshSettings
from floatroad_runtime.hydro.bem.model import BemModel, bem_model, bem_set
from floatroad_runtime.hydro.bem.radiation_fit import FitSettings, RadiationStateSpace

__all__ = ["BemModel", "FitSettings", "MeshSettings", "RadiationStateSpace", "RoadGeometry",
           "bem_model", "bem_set", "dof_names", "kinematic_map", "write_bem_dataset"]
