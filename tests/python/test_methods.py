"""The methods as functions over NumPy arrays, on small hand-made inputs whose answers are known."""
import math

import numpy as np
import pytest

import sketchbench as sb
from conftest import grid, uv_sphere


def front_camera(size=256, scale=1.5):
    c = sb.Camera()
    c.position = [0.0, 0.0, 5.0]
    c.focal_point = [0.0, 0.0, 0.0]
    c.up = [0.0, 1.0, 0.0]
    c.parallel_scale = scale
    c.width = c.height = size
    return c


# ---- cameras, meshes, errors ---------------------------------------------------------

def test_camera_projects_the_focal_point_to_the_image_centre_and_round_trips_json():
    c = front_camera(200)
    px, depth = c.project(np.array([[0.0, 0.0, 0.0], [1.5, 0.0, 0.0], [0.0, 1.5, 0.0]]))
    assert np.allclose(px[0], [100, 100]) and np.allclose(px[1], [200, 100]) and np.allclose(px[2], [100, 0])
    assert sb.Camera.from_json(c.to_json()).to_json() == c.to_json()


def test_bad_arrays_raise_errors_that_name_the_problem():
    V, F = uv_sphere(6, 8)
    with pytest.raises(sb.InvalidArgumentError, match=r"V must be an \(n, 3\) array"):
        sb.vertex_normals(V[:, :2], F)
    bad = F.copy()
    bad[3, 1] = len(V) + 5
    with pytest.raises(sb.InvalidMeshError, match="F\\[3\\] names vertex"):
        sb.vertex_normals(V, bad)
    with pytest.raises(sb.FileNotFoundError) as e:
        sb.read_mesh("/nonexistent/mesh.off")
    assert isinstance(e.value, FileNotFoundError)  # also the builtin a Python user catches
    with pytest.raises(sb.InvalidArgumentError, match="no parameter 'band_treshold'.*band_threshold"):
        sb.occluding_contours(V, F, front_camera(), band_treshold=0.2)
    with pytest.raises(sb.InvalidArgumentError, match="band_threshold"):
        sb.occluding_contours(V, F, front_camera(), band_threshold=2.0)  # outside [0, 1]


def test_mesh_round_trip_through_a_file(tmp_path):
    V, F = uv_sphere(8, 12)
    path = str(tmp_path / "s.obj")
    sb.write_mesh(path, V, F)
    V2, F2 = sb.read_mesh(path)
    assert V2.shape == V.shape and np.allclose(np.sort(V2, axis=0), np.sort(V, axis=0), atol=1e-6)
    assert F2.shape == F.shape


# ---- contours and correspondence -----------------------------------------------------

def test_the_occluding_contour_of_a_sphere_seen_from_the_front_is_its_equator():
    V, F = uv_sphere(24, 48)
    r = sb.occluding_contours(V, F, front_camera())
    assert r.curves and r.ndotv.shape == (len(V),)
    points = np.vstack(r.curves)
    assert np.allclose(np.hypot(points[:, 0], points[:, 1]), 1.0, atol=0.02)
    assert np.abs(points[:, 2]).max() < 0.05
    assert any(r.closed)


def test_correspondence_of_equal_curves_pairs_point_with_point():
    sketch = np.array([[10.0 * i, 5.0] for i in range(11)])
    contour = np.array([[0.1 * i, 0.0, 0.0] for i in range(11)])
    c = sb.correspond_curves(sketch, contour, anchors=[(0, 0), (10, 10)])
    assert len(c.sketch) == len(c.contour)
    assert np.allclose(c.sketch[:, 0] / 100.0, c.contour[:, 0] / 1.0, atol=1e-9)


# ---- deformations: factor once, solve many ---------------------------------------------

@pytest.mark.parametrize("make", [
    lambda V, F, h: sb.LaplacianEditor(V, F, h),
    lambda V, F, h: sb.ArapDeformer(V, F, h),
    lambda V, F, h: sb.MeanValueDeformer(V, F, h, iterations=60, tolerance=1e-12),
])
def test_every_deformer_moves_a_plate_with_its_translated_boundary(make):
    V, F, boundary = grid(9)
    d = make(V, F, boundary)
    t = np.array([0.2, -0.1, 0.3])
    moved = d.solve(V[boundary] + t)
    assert np.abs(moved - (V + t)).max() < 1e-3
    rest = d.solve(V[boundary])  # solve again with other targets: the rest shape back
    assert np.abs(rest - V).max() < 1e-3


def test_laplacian_editing_bends_a_plate_smoothly_and_keeps_its_handles():
    V, F, boundary = grid(11)
    centre = 60  # the middle vertex
    handles = np.concatenate([boundary, [centre]]).astype(np.int32)
    lme = sb.LaplacianEditor(V, F, handles)
    targets = V[handles].copy()
    targets[-1, 2] = 0.25
    out = lme.solve(targets)
    assert abs(out[centre, 2] - 0.25) < 0.03
    z = out[:, 2].reshape(11, 11)
    assert z[5, 5] == z.max() and z[5, 3] > z[5, 1] > 0  # falls off towards the pinned boundary
    assert lme.region_size == 121  # the whole plate: every vertex lies within the region's radius
    with pytest.raises(sb.InvalidArgumentError, match="one row per handle"):
        lme.solve(targets[:-1])


def test_linear_blend_skinning_blends_two_bones_by_their_weights():
    rest = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    W = np.array([[1.0, 0.0], [0.5, 0.5], [0.0, 1.0]])
    T = np.stack([np.eye(4), np.eye(4)])
    T[1, :3, 3] = [0.0, 2.0, 0.0]
    out = sb.linear_blend_skinning(rest, W, T)
    assert np.allclose(out, [[0, 0, 0], [1, 1, 0], [2, 2, 0]])


# ---- descriptors ---------------------------------------------------------------------

def disk(size=96, r=30, cx=48, cy=48):
    yy, xx = np.mgrid[0:size, 0:size]
    return ((xx - cx) ** 2 + (yy - cy) ** 2 <= r * r).astype(np.uint8)


def rectangle(size=96, w=50, h=20):
    m = np.zeros((size, size), np.uint8)
    m[size // 2 - h // 2: size // 2 + h // 2, size // 2 - w // 2: size // 2 + w // 2] = 1
    return m


def test_2d_descriptors_are_invariant_where_they_should_be():
    r, turned = rectangle(), np.ascontiguousarray(rectangle().T)  # turned by 90 degrees
    for describe in (sb.zernike_descriptor, sb.fourier_descriptor):
        same = sb.descriptor_distance(describe(r), describe(turned))
        other = sb.descriptor_distance(describe(r), describe(disk()))
        assert same < 0.2 * other, describe.__name__
    # A disk's centroid-distance signature is flat: no Fourier coefficient above noise.
    assert np.abs(sb.fourier_descriptor(disk(r=40))).max() < 0.02
    a, b = sb.shape_context(r), sb.shape_context(turned)
    assert sb.shape_context_distance(a, b) < sb.shape_context_distance(a, sb.shape_context(disk()))
    assert a.histograms.shape[0] == a.points.shape[0] == 100


def test_idsc_and_diffusion_rerank():
    # A U shape: the inner-distance shape context tells it from a bar, and matches its mirror image with mirror=True.
    u = np.zeros((120, 120), np.uint8)
    u[20:100, 20:40] = 1
    u[20:110, 80:100] = 1  # the right arm longer: not its own mirror image
    u[80:100, 20:100] = 1
    a, m = sb.idsc(u, mirror=True), sb.idsc(np.ascontiguousarray(u[:, ::-1]), mirror=True)
    assert a.histograms.shape == (100, 60)  # 5 distance x 12 angle bins
    assert sb.shape_context_distance(m, a) < sb.shape_context_distance(a, sb.idsc(rectangle(), mirror=True))
    # Two chains of points 2.5 apart: diffusion ranks each item's own chain first.
    X = np.array([[i, 0.0] for i in range(10)] + [[i, 2.5] for i in range(10)])
    D = np.linalg.norm(X[:, None] - X[None], axis=2)
    R = sb.diffusion_rerank(D, neighbours=3, sigma_neighbours=2, alpha=0.5)
    assert R.shape == (20, 20) and np.allclose(R, R.T) and np.all(np.diag(R) == 0)
    for i in range(20):
        nearest = [j for j in np.argsort(R[i], kind="stable") if j != i][:9]
        assert all((j < 10) == (i < 10) for j in nearest), i
    with pytest.raises(sb.InvalidArgumentError, match="not square"):
        sb.diffusion_rerank(np.zeros((2, 3)))


def test_read_image_reads_what_was_written_and_names_a_missing_file(tmp_path):
    import matplotlib.image
    a = np.zeros((20, 30), np.uint8)
    a[5:15, 10:25] = 255
    path = str(tmp_path / "shape.png")
    matplotlib.image.imsave(path, a, cmap="gray", vmin=0, vmax=255)
    g = sb.read_image(path)
    assert g.shape == (20, 30) and g.dtype == np.uint8
    assert np.array_equal(g > 127, a > 127)  # top row first, as written
    with pytest.raises(sb.Error, match="nothing.png"):
        sb.read_image(str(tmp_path / "nothing.png"))


def test_3d_descriptors_are_repeatable_with_their_seed():
    V, F = uv_sphere(12, 24)
    d1, d2 = sb.d2_descriptor(V, F, pairs=20000, seed=3), sb.d2_descriptor(V, F, pairs=20000, seed=3)
    assert np.array_equal(d1, d2) and abs(d1.sum() - 1.0) < 1e-6
    assert not np.array_equal(d1, sb.d2_descriptor(V, F, pairs=20000, seed=4))
    e1, e2 = sb.esf_descriptor(V, F, points=1000, seed=2), sb.esf_descriptor(V, F, points=1000, seed=2)
    assert np.array_equal(e1, e2)


# ---- retrieval -----------------------------------------------------------------------

def box_mesh_file(path, lengths):
    V, F = sb.box_mesh(np.array(lengths, float), np.eye(3), np.zeros(2))
    sb.write_mesh(path, V - V.mean(axis=0), F)
    return path


def test_an_index_built_from_python_finds_the_model_of_its_own_view(tmp_path):
    files = [box_mesh_file(str(tmp_path / "tall.off"), [10, 60, 10]),
             box_mesh_file(str(tmp_path / "flat.off"), [60, 10, 40])]
    V, F = uv_sphere(16, 32)
    sb.write_mesh(str(tmp_path / "ball.off"), V, F)
    files.append(str(tmp_path / "ball.off"))
    seen = []
    index = sb.build_index(files, vocabulary=16, training_models=3, view_size=96, azimuths=2, elevations=[15.0],
                           progress=lambda f, m: seen.append(f))
    assert seen and [m.name for m in index.models] == ["tall", "flat", "ball"]
    for k, path in enumerate(files):
        V, F = sb.read_mesh(path)
        drawing = sb.render_line_drawing(V, F, sb.camera_for_view(V, F, azimuth=0, elevation=15, size=96))
        hits = index.query(drawing, top=3)
        assert hits[0].name == index.models[k].name, [(h.name, h.score) for h in hits]
    index.save(str(tmp_path / "i.sbidx"))
    again = sb.SketchIndex.load(str(tmp_path / "i.sbidx"))
    assert [h.name for h in again.query(drawing, top=3)] == [h.name for h in index.query(drawing, top=3)]
    with pytest.raises(sb.CancelledError):
        sb.build_index(files, vocabulary=16, training_models=3, view_size=96, azimuths=2, elevations=[15.0],
                       progress=lambda f, m: False)
    with pytest.raises(sb.FileFormatError):
        (tmp_path / "junk.sbidx").write_text("not an index")
        sb.SketchIndex.load(str(tmp_path / "junk.sbidx"))


# ---- shape from shading, boxes, line of action ---------------------------------------------

def test_shape_from_shading_of_a_sphere_and_its_error_measure():
    height, mask = sb.sphere_height(64, 24)
    image = sb.render_shading(height, light=(0.0, 0.0, 1.0))
    truth = sb.sfs_errors(height, height, mask)
    assert truth.normal_deg_mean < 1e-6 and abs(truth.scale - 1) < 1e-9
    r = sb.shape_from_shading(image, mask, method="tsai-shah", tsai_shah_iterations=2)
    assert r.height.shape == (64, 64) and np.isfinite(r.height).all()
    assert (r.height[mask == 0] == 0).all() and len(r.energy) >= 2
    # The reconstructing method recovers the dome the right way up (oblique light: it is well posed).
    oblique = sb.render_shading(height, light=(0.3, 0.2, 1.0))
    lm = sb.shape_from_shading(oblique, mask, method="height-lm", light_x=0.3, light_y=0.2, light_z=1.0)
    e = sb.sfs_errors(lm.height, height, mask)
    assert e.normal_deg_mean < 5 and e.free_scale > 0.5
    bowl = sb.sfs_errors(-height, height, mask)  # an upside-down answer is never flipped by the alignment
    assert bowl.scale == 0 and bowl.free_scale < 0 and bowl.normal_deg_free < 1e-6
    with pytest.raises(sb.InvalidArgumentError, match="Method.*yang-han"):
        sb.shape_from_shading(image, mask, method="horn")
    with pytest.raises(sb.CancelledError):
        sb.shape_from_shading(image, mask, iterations=5, progress=lambda f, m: False)


def test_a_box_is_recovered_from_its_projected_corners():
    axis = np.array([1.0, 2.0, 0.5]) / np.linalg.norm([1.0, 2.0, 0.5])
    angle = 0.6
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    R = np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K
    lengths = np.array([80.0, 50.0, 30.0])
    corners = sb.project_box(lengths, R, np.array([200.0, 300.0]))
    visible = {k: corners[k] for k in "FGEBHCA"}
    box = sb.infer_box(visible, fit=False)
    assert np.allclose(box.lengths, lengths, rtol=1e-6) or np.allclose(sb.infer_box(visible, solution="alternative", fit=False).lengths, lengths, rtol=1e-6)
    with pytest.raises(sb.InvalidArgumentError, match="letters A-H"):
        sb.infer_box({"Z": (0, 0)})


def test_a_box_drawn_as_its_nine_visible_edges_is_read_back():
    R = np.array([[0.8, 0.0, 0.6], [0.2, 0.94, -0.27], [-0.56, 0.34, 0.75]])
    R, _ = np.linalg.qr(R)
    R = R * np.sign(np.linalg.det(R))
    lengths = np.array([90.0, 60.0, 70.0])
    c = sb.project_box(lengths, R, np.array([250.0, 300.0]))
    depth = {k: (R @ (lengths * np.array(o))) [2] for k, o in
             {"F": (0, 0, 0), "G": (1, 0, 0), "E": (0, 1, 0), "B": (0, 0, 1), "H": (1, 1, 0), "C": (1, 0, 1), "A": (0, 1, 1), "D": (1, 1, 1)}.items()}
    hidden = min(depth, key=depth.get)
    edges = ["FG", "FE", "FB", "GH", "GC", "EH", "EA", "BC", "BA", "HD", "CD", "AD"]
    strokes = [np.linspace(np.asarray(c[a]), np.asarray(c[b]), 40) for a, b in edges if hidden not in (a, b)]
    box = sb.box_from_strokes(strokes)
    assert box.edges == 9 and box.hidden == "D" and not box.necker_ambiguous
    assert sorted(np.round(box.lengths, 3)) == pytest.approx(sorted(lengths), rel=1e-3)
    with pytest.raises(sb.InvalidSketchError, match="only two directions"):
        sb.box_from_strokes([np.array([[0.0, 0.0], [100.0, 0.0], [100.0, 50.0], [0.0, 50.0], [0.0, 0.0]])])


def test_a_straight_chain_lies_on_a_straight_line_of_action():
    stroke = np.array([[100.0 + 3 * i, 100.0 + 4 * i] for i in range(61)])  # 300 px long, direction (0.6, 0.8)
    r = sb.fit_line_of_action([90.0, 120.0], [100.0, 100.0, 100.0], [0.0, 0.3, -0.2], stroke)
    assert r.fit_error_px < 1.0 and r.iterations >= 1
    assert r.joints.shape == (4, 2)


def test_deformer_and_correspondence_parameters_are_the_template_pipelines_schema():
    V, F, boundary = grid(7)
    with pytest.raises(sb.InvalidArgumentError, match="handle_weight"):
        sb.LaplacianEditor(V, F, boundary, handle_weight=0.0)  # below the schema's 0.001
    with pytest.raises(sb.InvalidArgumentError, match="no parameter 'weights'.*cotangent_weights"):
        sb.LaplacianEditor(V, F, boundary, weights="uniform")
    uniform = sb.LaplacianEditor(V, F, boundary, cotangent_weights=False)
    assert np.abs(uniform.solve(V[boundary]) - V).max() < 1e-9
    with pytest.raises(sb.InvalidArgumentError, match="iterations"):
        sb.MeanValueDeformer(V, F, boundary, iterations=0)  # at least 1
    assert "even_rule_passes" in sb.correspond_curves.__doc__ and "cotangent_weights" in sb.LaplacianEditor.__doc__
    with pytest.raises(sb.InvalidArgumentError, match="max_anchors"):
        sb.correspond_curves(np.zeros((3, 2)), np.zeros((3, 3)), max_anchors=-1)


def test_box_inference_follows_the_filters_rule_on_noisy_corners():
    R = np.eye(3)
    corners = sb.project_box(np.array([60.0, 40.0, 30.0]), R, np.array([100.0, 200.0]))
    rng = np.random.default_rng(3)
    noisy = {k: np.asarray(corners[k]) + rng.normal(0, 1.0, 2) for k in "FGEBHCA"}
    closed = sb.infer_box(noisy, fit=False)
    fitted = sb.infer_box(noisy)  # Fit on, seven corners: the least-squares fit from every root
    assert fitted.residual_px <= closed.residual_px + 1e-9
    with pytest.raises(sb.InvalidArgumentError, match="solution"):
        sb.infer_box(noisy, solution="mirror")
