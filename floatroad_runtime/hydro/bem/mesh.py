"""Capytaine body of the pontoon chain: one hull, per-pontoon heave and pitch DOFs, lid.

The hull is meshed as a single :class:`capytaine.FloatingBody` that is symmetric about the
vertical plane y = 0 along the road (Capytaine then solves two half-size systems) and, when the
road reads the same backwards (the thesis-final road does), also about its mid-length: nested
``ReflectionSymmetricMesh`` es, four quarter-size systems, in a frame centred on the mid-length
(:func:`mesh_x_shift`). Faces are assigned to pontoons by position, so the DOFs do not depend on
Capytaine's face order. Each pontoon's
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
    panel_size_y : float, m, optional
        Target edge length across the road (y) if different from ``panel_size`` (which then
        applies along x and z). None (default): square panels.
    """

    panel_size: float = 0.35
    lid: bool = False
    panel_size_y: float | None = None

    def __post_init__(self) -> None:
        if not self.panel_size > 0.0:
            raise ValueError(f"panel_size must be positive, got {self.panel_size}")
        if self.panel_size_y is not None and not self.panel_size_y > 0.0:
            raise ValueError(f"panel_size_y must be positive, got {self.panel_size_y}")

    @property
    def size_y(self) -> float:
        return self.panel_size if self.panel_size_y is None else self.panel_size_y

    def key(self) -> dict:
        """Cache-key entries; ``panel_size_y`` only when set (square-panel keys unchanged)."""
        out = {"panel_size": self.panel_size, "lid": self.lid}
        if self.panel_size_y is not None:
            out["panel_size_y"] = self.panel_size_y
        return out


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


def _divisions(edge: float, h: float) -> int:
    return max(1, int(np.ceil(edge / h - 1e-9)))


def _box_half(x0: float, length: float, nx: int, geometry: RoadGeometry, settings: MeshSettings,
              left_wall: bool, right_wall: bool):
    """Hull and lid pieces of the box x0 <= x <= x0 + length on the half y <= 0."""
    half_b, d, h = 0.5 * geometry.width, geometry.draft, settings.panel_size
    ny, nz = _divisions(half_b, settings.size_y), _divisions(d, h)
    ex, ey, ez = np.array([length, 0, 0]), np.array([0, half_b, 0]), np.array([0, 0, d])
    hull = [
        _grid((x0, -half_b, -d), ex, ey, nx, ny, (0, 0, -1)),      # bottom
        _grid((x0, -half_b, -d), ex, ez, nx, nz, (0, -1, 0)),      # long side y = -B/2
    ]
    if left_wall:
        hull.append(_grid((x0, -half_b, -d), ey, ez, ny, nz, (-1, 0, 0)))
    if right_wall:
        hull.append(_grid((x0 + length, -half_b, -d), ey, ez, ny, nz, (1, 0, 0)))
    lid = _grid((x0, -half_b, 0.0), ex, ey, nx, ny, (0, 0, -1))
    return hull, lid


def fore_aft_symmetric(geometry: RoadGeometry, settings: MeshSettings | None = None) -> bool:
    """Whether the mesh of the road is symmetric about its mid-length (x -> -x).

    True when the pontoon lengths read the same backwards and, for an odd number of pontoons,
    the middle pontoon has an even number of panels along x (so that no panel straddles the
    mid-plane; the mesh is then identical to the one built without this symmetry).
    """
    settings = settings or MeshSettings()
    lengths = np.asarray(geometry.lengths)
    if not np.allclose(lengths, lengths[::-1], rtol=0.0, atol=1e-9):
        return False
    n = geometry.n_pontoons
    return n % 2 == 0 or _divisions(lengths[n // 2], settings.panel_size) % 2 == 0


def _half_pieces(geometry: RoadGeometry, settings: MeshSettings, fore_aft: bool):
    """Hull and lid pieces on y <= 0 (and x <= mid-length if ``fore_aft``), geometry frame."""
    n, gap, h = geometry.n_pontoons, geometry.gap, settings.panel_size
    hull, lid = [], []
    for i in range(n // 2 if fore_aft else n):
        length = geometry.lengths[i]
        pieces, top = _box_half(geometry.x_start[i], length, _divisions(length, h), geometry,
                                settings, i == 0 or gap > 0.0, i == n - 1 or gap > 0.0)
        hull += pieces
        lid.append(top)
    if fore_aft and n % 2 == 1:  # the left half of the middle pontoon
        m = n // 2
        length = geometry.lengths[m]
        pieces, top = _box_half(geometry.x_start[m], 0.5 * length, _divisions(length, h) // 2,
                                geometry, settings, m == 0 or gap > 0.0, False)
        hull += pieces
        lid.append(top)
    return hull, lid


def _symmetric_mesh(pieces, shift: float, fore_aft: bool, name: str):
    import capytaine as cpt
    from capytaine.meshes.symmetric_meshes import ReflectionSymmetricMesh

    v, f = _join(pieces)
    v = v - np.array([shift, 0.0, 0.0])
    mesh = cpt.Mesh(v, f, name=f"{name}_part", auto_clean=False, auto_check=False)
    if fore_aft:
        mesh = ReflectionSymmetricMesh(mesh, plane="xOz", name=f"{name}_half")
        return ReflectionSymmetricMesh(mesh, plane="yOz", name=name)
    return ReflectionSymmetricMesh(mesh, plane="xOz", name=name)


def _face_owner(mesh, geometry: RoadGeometry, shift: float) -> np.ndarray:
    """Pontoon of each face of the merged mesh: the one containing a point just inside it."""
    inside = mesh.faces_centers[:, 0] + shift - 1e-6 * mesh.faces_normals[:, 0]
    edges = geometry.x_start + np.asarray(geometry.lengths)
    owner = np.searchsorted(edges, inside)
    ok = (owner < geometry.n_pontoons) & (inside >= geometry.x_start[np.minimum(
        owner, geometry.n_pontoons - 1)])
    if not np.all(ok):
        raise RuntimeError("BEM mesh: a face lies outside every pontoon")
    return owner


def mesh_x_shift(geometry: RoadGeometry, settings: MeshSettings | None = None,
                 fore_aft: bool | None = None) -> float:
    """x of the geometry frame at the origin of the body's frame, m.

    Capytaine's fore-aft symmetry plane is x = 0, so a fore-aft symmetric body is built in a frame
    centred on the road's mid-length (body x = geometry x - shift); otherwise shift = 0.
    """
    if fore_aft is None:
        fore_aft = fore_aft_symmetric(geometry, settings)
    return 0.5 * geometry.total_length if fore_aft else 0.0


def build_body(geometry: RoadGeometry, settings: MeshSettings | None = None, *,
               fore_aft: bool | None = None):
    """Capytaine body of the whole road with DOFs ``p<i>__Heave`` and ``p<i>__Pitch``.

    Parameters
    ----------
    geometry : RoadGeometry
    settings : MeshSettings, optional
    fore_aft : bool, optional
        Use the symmetry about the road's mid-length as well as y = 0 (four quarter-size blocks
        instead of two halves; same mesh, same coefficients to round-off). Default: whenever
        :func:`fore_aft_symmetric`. The body's frame is then shifted along x by
        :func:`mesh_x_shift` (radiation coefficients do not depend on it; phases of excitation
        forces do).

    Returns
    -------
    capytaine.FloatingBody
        DOFs in the order of :func:`~floatroad_runtime.hydro.bem.kinematics.bem_dof_names`.
    """
    import capytaine as cpt
    from capytaine.bodies.dofs import DofOnSubmesh, RotationDof, TranslationDof

    settings = settings or MeshSettings()
    symmetric = fore_aft_symmetric(geometry, settings)
    if fore_aft is None:
        fore_aft = symmetric
    elif fore_aft and not symmetric:
        raise ValueError("fore_aft=True needs a road whose mesh is symmetric about mid-length")
    shift = mesh_x_shift(geometry, settings, fore_aft)
    hull_pieces, lid_pieces = _half_pieces(geometry, settings, fore_aft)
    hull_mesh = _symmetric_mesh(hull_pieces, shift, fore_aft, "road_hull")
    lid_mesh = _symmetric_mesh(lid_pieces, shift, fore_aft, "road_lid") if settings.lid else None
    owner = _face_owner(hull_mesh, geometry, shift)
    dofs = {}
    names = bem_dof_names(geometry.n_pontoons)
    for i, xc in enumerate(geometry.x_centre):
        mask = owner == i
        dofs[names[2 * i]] = DofOnSubmesh(TranslationDof(direction=(0.0, 0.0, 1.0)), mask)
        dofs[names[2 * i + 1]] = DofOnSubmesh(
            RotationDof(rotation_center=(float(xc - shift), 0.0, 0.0), direction=(0.0, 1.0, 0.0)),
            mask)
    body = cpt.FloatingBody(mesh=hull_mesh, lid_mesh=lid_mesh, dofs=dofs, name="road")
    LOG.debug("BEM mesh: %d hull panels, %d lid panels, symmetry %s", hull_mesh.nb_faces,
              0 if lid_mesh is None else lid_mesh.nb_faces, "y, x" if fore_aft else "y")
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
