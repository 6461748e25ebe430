"""Capytaine body of the pontoon chain: one hull, per-pontoon heave and pitch DOFs, lid.

The hull is meshed as a single :class:`capytaine.FloatingBody` that is symmetric about the
vertical plane y = 0 along the road (Capytaine then solves two half-size systems). Each pontoon's
faces carry its own heave (z, upward) and pitch (about +y through its centre at z = 0) DOF, so
one radiation solve per DOF gives the full coupled 2N x 2N matrices. A lid at z = 0 inside
every pontoon removes the irregular frequencies (for a 4.5 x 5.4 x 0.164 m box the first one is
near 7.8 rad/s). The lid is optional, see :class:`MeshSettings`.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from floatroad_runtime.hydro.bem.geometry import RoadGeometry
from floatroad_runtime.hydro.bem.kinematics import bem_dof_names

LOG = logging.getLogger(__name__)


@dataclass(frozen=True)
class MeshSettings:
    """Panel size of the BEM mesh.

    Attributes
    ----------
    panel_size : float, m
        Target edge length of a panel; each face of a box is divided into
        ``ceil(edge / panel_size)`` panels per direction (at least one).
    lid : bool
        Mesh a lid at z = 0 inside each pontoon (irregular-frequency removal). Off by default:
        on this very shallow hull (draft 0.164 m) a lid meshed as coarsely as the hull spoils
        the coefficients above ~3 rad/s (docs/bem.md); sweeps stay below the first irregular
        frequency instead (:func:`first_irregular_frequency`).
    """

    panel_size: float = 0.35
    lid: bool = False

    def __post_init__(self) -> None:
        if not self.panel_size > 0.0:
            raise ValueError(f"panel_size must be positive, got {self.panel_size}")


def _grid(origin, edge_u, edge_v, nu: int, nv: int, normal) -> tuple[np.ndarray, np.ndarray]:
    """Structured quads on the parallelogram origin + s u + t v, oriented to ``normal``."""
    origin, edge_u, edge_v = (np.asarray(a, dtype=float) for a in (origin, edge_u, edge_v))
    s, t = np.meshgrid(np.linspace(0, 1, nu + 1), np.linspace(0, 1, nv + 1), indexing="ij")
    vertices = origin + s[..., None] * edge_u + t[..., None] * edge_v
    vertices = vertices.reshape(-1, 3)
    idx = np.arange((nu + 1) * (nv + 1)).reshape(nu + 1, nv + 1)
    faces = np.stack([idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]], axis=-1)
    faces = faces.reshape(-1, 4)
    if np.dot(np.cross(edge_u, edge_v), normal) < 0:
        faces = faces[:, ::-1]
    return vertices, faces


def _join(pieces) -> tuple[np.ndarray, np.ndarray]:
    vertices, faces, offset = [], [], 0
    for v, f in pieces:
        vertices.append(v)
        faces.append(f + offset)
        offset += v.shape[0]
    return np.concatenate(vertices), np.concatenate(faces)


def _pontoon_half(geometry: RoadGeometry, i: int, settings: MeshSettings):
    """Hull and lid pieces of pontoon i on the half y <= 0."""
    length, half_b, d = geometry.lengths[i], 0.5 * geometry.width, geometry.draft
    x0 = geometry.x_start[i]
    h = settings.panel_size
    nx = max(1, int(np.ceil(length / h - 1e-9)))
    ny = max(1, int(np.ceil(half_b / h - 1e-9)))
    nz = max(1, int(np.ceil(d / h - 1e-9)))
    ex, ey, ez = np.array([length, 0, 0]), np.array([0, half_b, 0]), np.array([0, 0, d])
    hull = [
        _grid((x0, -half_b, -d), ex, ey, nx, ny, (0, 0, -1)),      # bottom
        _grid((x0, -half_b, -d), ex, ez, nx, nz, (0, -1, 0)),      # long side y = -B/2
    ]
    n = geometry.n_pontoons
    if i == 0 or geometry.gap > 0.0:
        hull.append(_grid((x0, -half_b, -d), ey, ez, ny, nz, (-1, 0, 0)))
    if i == n - 1 or geometry.gap > 0.0:
        hull.append(_grid((x0 + length, -half_b, -d), ey, ez, ny, nz, (1, 0, 0)))
    lid = _grid((x0, -half_b, 0.0), ex, ey, nx, ny, (0, 0, -1))
    return hull, lid


def build_body(geometry: RoadGeometry, settings: MeshSettings | None = None):
    """Capytaine body of the whole road with DOFs ``p<i>__Heave`` and ``p<i>__Pitch``.

    Returns
    -------
    capytaine.FloatingBody
        DOFs in the order of :func:`~floatroad_runtime.hydro.bem.kinematics.bem_dof_names`.
    """
    import capytaine as cpt
    from capytaine.bodies.dofs import DofOnSubmesh, RotationDof, TranslationDof
    from capytaine.meshes.symmetric_meshes import ReflectionSymmetricMesh

    settings = settings or MeshSettings()
    hull_pieces, lid_pieces, owner = [], [], []
    for i in range(geometry.n_pontoons):
        hull, lid = _pontoon_half(geometry, i, settings)
        hull_pieces += hull
        lid_pieces.append(lid)
        owner += [np.full(f.shape[0], i) for _, f in hull]
    v, f = _join(hull_pieces)
    half = cpt.Mesh(v, f, name="road_half_hull", auto_clean=False, auto_check=False)
    hull_mesh = ReflectionSymmetricMesh(half, plane="xOz", name="road_hull")
    owner_half = np.concatenate(owner)
    owner_full = np.concatenate([owner_half, owner_half])  # faces: half, then its mirror image
    lid_mesh = None
    if settings.lid:
        lv, lf = _join(lid_pieces)
        lid_mesh = ReflectionSymmetricMesh(
            cpt.Mesh(lv, lf, name="road_half_lid", auto_clean=False, auto_check=False),
            plane="xOz", name="road_lid")
    dofs = {}
    names = bem_dof_names(geometry.n_pontoons)
    for i, xc in enumerate(geometry.x_centre):
        mask = owner_full == i
        dofs[names[2 * i]] = DofOnSubmesh(TranslationDof(direction=(0.0, 0.0, 1.0)), mask)
        dofs[names[2 * i + 1]] = DofOnSubmesh(
            RotationDof(rotation_center=(float(xc), 0.0, 0.0), direction=(0.0, 1.0, 0.0)), mask)
    body = cpt.FloatingBody(mesh=hull_mesh, lid_mesh=lid_mesh, dofs=dofs, name="road")
    LOG.debug("BEM mesh: %d hull panels, %d lid panels", hull_mesh.nb_faces,
              0 if lid_mesh is None else lid_mesh.nb_faces)
    return body


def first_irregular_frequency(geometry: RoadGeometry, g: float = 9.81) -> float:
    """Lowest irregular frequency of the lid-less hull, rad/s.

    The interior Dirichlet eigenfrequency of a box of waterplane ``l x B`` and draft d,
    ``omega^2 = pi g p / tanh(pi d p)`` with ``p = sqrt(1/l^2 + 1/B^2)`` (the estimate Capytaine
    uses); ``l`` is the length of each separate hull (the whole road when ``gap = 0``).
    """
    spans = [geometry.total_length] if geometry.gap == 0.0 else list(geometry.lengths)
    p = np.hypot(1.0 / np.asarray(spans), 1.0 / geometry.width)
    omega = np.sqrt(np.pi * g * p / np.tanh(np.pi * geometry.draft * p))
    return float(omega.min())
