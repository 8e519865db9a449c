"""The vtkSb* filters from Python: generated from the registry and the schemas, real VTK objects."""
import numpy as np
import pytest
import vtkmodules.vtkCommonDataModel as vtk_data
import vtkmodules.vtkCommonExecutionModel as vtk_exec
import vtkmodules.vtkFiltersCore as vtk_core
import vtkmodules.vtkFiltersSources as vtk_sources
from vtkmodules.util import numpy_support

import sketchbench as sb


def test_every_registered_filter_is_a_class_with_its_schema_as_properties():
    assert len(sb.filters) == len(sb.filter_names()) >= 21
    for name in sb.filter_names():
        cls = sb.filters[name]
        assert getattr(sb, name) is cls
        d = sb.describe_filter(name)
        f = cls()
        assert f.IsA(name) and f.GetClassName() == name and isinstance(f, vtk_exec.vtkAlgorithm)
        for spec in d["properties"]:
            # The default is the schema's (Params{}), read through the property and VTK's Get method alike.
            assert getattr(f, spec["name"]) == spec["default"], (name, spec["name"])
            assert getattr(f, "Get" + spec["name"])() == spec["default"]
            doc = getattr(cls, spec["name"]).__doc__
            assert spec["doc"] in doc and spec["keyword"] in doc
        assert d["doc"] in cls.__doc__


def test_properties_are_checked_and_a_refused_value_changes_nothing():
    f = sb.vtkSbMeshClean()
    f.MergeTolerance = 0.001
    assert f.MergeTolerance == 0.001
    with pytest.raises(sb.InvalidArgumentError) as e:
        f.MergeTolerance = 5.0
    assert "MergeTolerance" in str(e.value) and e.value.code == "invalid-argument"
    assert isinstance(e.value, ValueError) and isinstance(e.value, sb.Error)
    assert f.MergeTolerance == 0.001
    with pytest.raises(sb.InvalidArgumentError):
        f.RemoveNonManifoldFaces = 1  # a bool property takes True or False
    with pytest.raises(AttributeError):
        f.MergeTolerence = 0.1  # a misspelt property is refused, not silently added
    f.set("merge_tolerance", 0.002)  # the keyword form
    assert f.get("MergeTolerance") == 0.002
    f.SetMergeTolerance(0.003)
    assert f.GetMergeTolerance() == 0.003
    assert sb.vtkSbMeshClean(merge_tolerance=0.004).MergeTolerance == 0.004
    f.reset()
    assert f.MergeTolerance == sb.describe_filter("vtkSbMeshClean")["properties"][0]["default"]


def test_a_filter_connects_to_vtk_objects_both_ways():
    source = vtk_sources.vtkSphereSource()
    source.SetThetaResolution(24)
    source.SetPhiResolution(12)
    clean = sb.vtkSbMeshClean()
    clean.SetInputConnection(source.GetOutputPort())
    normals = vtk_core.vtkPolyDataNormals()  # downstream of a SketchBench filter
    normals.SetInputConnection(clean.GetOutputPort())
    normals.Update()
    source.Update()
    assert normals.GetOutput().GetNumberOfPoints() > 0
    assert clean.GetOutput().GetNumberOfPolys() == source.GetOutput().GetNumberOfPolys()
    # It is a VTK algorithm: VTK hands back the same Python object (with its properties).
    assert isinstance(clean, vtk_exec.vtkPolyDataAlgorithm)
    assert normals.GetInputAlgorithm() is clean
    assert normals.GetInputAlgorithm().MergeTolerance == clean.MergeTolerance
    producer = vtk_exec.vtkTrivialProducer()
    producer.SetOutput(clean.GetOutput())
    assert producer.GetOutputDataObject(0).GetNumberOfPoints() == clean.GetOutput().GetNumberOfPoints()


def test_a_filter_handed_to_vtk_keeps_its_class_after_python_lets_go():
    import gc
    source = vtk_sources.vtkSphereSource()
    normals = vtk_core.vtkPolyDataNormals()

    def connect():
        clean = sb.vtkSbMeshClean(MergeTolerance=0.01)
        clean.SetInputConnection(source.GetOutputPort())
        normals.SetInputConnection(clean.GetOutputPort())

    connect()
    gc.collect()
    back = normals.GetInputAlgorithm()  # only VTK holds it now
    assert type(back) is sb.vtkSbMeshClean and back.MergeTolerance == 0.01
    normals.Update()
    assert normals.GetOutput().GetNumberOfPoints() > 0


def test_update_raises_the_filters_own_error_class():
    contours = sb.vtkSbOccludingContours()
    contours.SetInputData(vtk_data.vtkPolyData())  # no points, no faces
    with pytest.raises(sb.InvalidMeshError) as e:
        contours.Update()
    assert e.value.code == "invalid-mesh" and "non-empty mesh" in str(e.value)
    # A required input left unconnected is the caller's mistake (it used to come out as a numerical failure).
    lme = sb.vtkSbLaplacianDeform()
    lme.SetInputData(0, vtk_data.vtkPolyData())
    with pytest.raises(sb.InvalidArgumentError) as e:
        lme.Update()
    assert "not optional" in str(e.value)


def shading_image(size=64):
    height, mask = sb.sphere_height(size, size * 0.4)
    image = sb.render_shading(height, light=(0.3, 0.2, 1.0)) * (mask > 0)
    data = vtk_data.vtkImageData()
    data.SetDimensions(size, size, 1)
    scalars = numpy_support.numpy_to_vtk(np.ascontiguousarray(image[::-1]).ravel().astype(np.float32), deep=True)
    data.GetPointData().SetScalars(scalars)
    return data


def test_progress_is_reported_and_returning_false_cancels():
    sfs = sb.vtkSbShapeFromShading(Iterations=6)
    sfs.SetInputData(shading_image())
    seen = []
    sfs.Update(progress=lambda fraction, message: seen.append((fraction, message)))
    assert len(seen) >= 3 and all(0 < f < 1 for f, _ in seen)
    assert sfs.GetOutput().GetPointData().GetArray("height") is not None

    sfs.Iterations = 7  # re-run
    calls = []

    def stop_at_second(fraction, message):
        calls.append(fraction)
        return len(calls) < 2

    with pytest.raises(sb.CancelledError):
        sfs.Update(progress=stop_at_second)
    assert len(calls) == 2  # the work stopped at the callback's word


def test_an_exception_in_the_progress_callback_stops_the_work_and_is_raised_as_itself():
    sfs = sb.vtkSbShapeFromShading(Iterations=6)
    sfs.SetInputData(shading_image())

    def broken(fraction, message):
        raise KeyError("from the callback")

    with pytest.raises(KeyError):
        sfs.Update(progress=broken)


def test_vtk_observers_see_the_filters_progress():
    sfs = sb.vtkSbShapeFromShading(Iterations=5)
    sfs.SetInputData(shading_image())
    fractions = []
    sfs.AddObserver("ProgressEvent", lambda obj, event: fractions.append(obj.GetProgress()))
    sfs.Update()
    assert len(fractions) >= 3


def test_a_session_filter_takes_a_session(tmp_path):
    import os
    from conftest import SOURCE_DIR
    session = os.path.join(SOURCE_DIR, "datasets", "sessions", "man_front_legs.json")
    corr = sb.vtkSbContourCorrespondence()
    assert sb.reads_session(corr) and not sb.reads_session(sb.vtkSbMeshClean())
    corr.set_session(session)
    with pytest.raises(sb.InvalidArgumentError):
        sb.vtkSbMeshClean().set_session(session)
