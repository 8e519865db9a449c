"""Build a pipeline in Python, run it, and save it as a project file that the workbench opens.

Run: ./run python docs/python/pipeline_project.py [OUT.sbproj]
then: ./run gui OUT.sbproj   (or: sketchbench pipeline run OUT.sbpipe)
"""
import os
import sys

import sketchbench as sb

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
out = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "man.sbproj")
mesh = os.path.join(root, "datasets", "cache", "cgal", "man.off")  # unpacked by ./run setup
os.makedirs(os.path.dirname(out), exist_ok=True)

p = sb.Pipeline()
man = p.add_file(mesh, id="man")
clean = p.add("vtkSbMeshClean", man, id="clean", merge_tolerance=1e-6)
p.add("vtkSbOccludingContours", clean, id="contours", Azimuth=90)

run = p.run(progress=lambda fraction, message: print(f"  {fraction:4.0%} {message}"))
for node, ms in run.ms.items():
    data = run.outputs[node][0]
    print(f"{node:9} {ms:7.1f} ms  {data.GetClassName()} with {data.GetNumberOfPoints()} points")

p.save(os.path.splitext(out)[0] + ".sbpipe")
p.save_project(out, title="The CGAL man, cleaned, with its contours from the side", result="clean")
project = sb.load_project(out)
print(f"saved {out}: mesh {project.meshes[0][0]}, filters {[f['id'] for f in project.filters]}")
