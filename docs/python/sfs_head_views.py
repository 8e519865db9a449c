"""height-lm on CGAL's head: the relief meshes of the truth and of the reconstruction, from the front and the side.

Run: ./run python docs/python/sfs_head_views.py [OUT.png]   (renders through `sketchbench render`: needs an X display)
Writes docs/images/sfs-height-lm-head.png by default.
"""
import os
import subprocess
import sys
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mpimg
import matplotlib.pyplot as plt

import sketchbench as sb

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "docs", "images", "sfs-height-lm-head.png")
cli = os.environ.get("SB_CLI", os.path.join(root, "build", "workbench", "cli", "sketchbench"))

V, F = sb.load_template("cgal:head.off")
truth, mask = sb.mesh_height(V, F, 128)
image = sb.render_shading(truth, light=(0.3, 0.2, 1.0)) * (mask > 0)
result = sb.shape_from_shading(image, mask, method="height-lm", light_x=0.3, light_y=0.2, light_z=1.0)
errors = sb.sfs_errors(result.height, truth, mask)
print(f"height-lm on head.off at 128 px: {errors.normal_deg_mean:.1f} degrees, scale {errors.scale:.2f}, {result.ms:.0f} ms")

with tempfile.TemporaryDirectory() as tmp:
    panels = []
    for name, height in (("truth", truth), ("height-lm", result.height)):
        RV, RF = sb.relief_mesh(height, mask)
        mesh = os.path.join(tmp, f"{name}.obj")
        sb.write_mesh(mesh, RV, RF)
        for view, side in (("0,0", "front"), ("70,20", "side")):
            png = os.path.join(tmp, f"{name}-{side}.png")
            subprocess.run([cli, "render", mesh, "--view", view, "--size", "300", "--out", png], check=True, capture_output=True)
            panels.append((f"{name}, {side}", mpimg.imread(png)))
    order = [panels[0], panels[2], panels[1], panels[3]]  # truth front, lm front, truth side, lm side
    fig, axes = plt.subplots(1, 4, figsize=(12, 3.3))
    for ax, (title, img) in zip(axes, order):
        ax.imshow(img)
        ax.set_title(title)
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(out, dpi=80)
print("wrote", out)
