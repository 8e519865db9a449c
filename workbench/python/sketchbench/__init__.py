"""SketchBench from Python: its VTK filters, its methods over NumPy arrays, its pipelines.

    import sketchbench as sb
    V, F = sb.load_template("cgal:man.off")
    lme = sb.LaplacianEditor(V, F, handles)         # factor once
    V2 = lme.solve(targets)                          # solve many

    clean = sb.vtkSbMeshClean(MergeTolerance=1e-6)   # a VTK algorithm (a vtkPolyDataAlgorithm)
    clean.SetInputConnection(reader.GetOutputPort())
    clean.Update(progress=lambda f, msg: print(f, msg))

Every failure raises a subclass of sketchbench.Error whose `code` names the
error class (InvalidMeshError, FileNotFoundError, CancelledError, ...).
See docs/python.md.
"""

import json as _json
import os as _os

# VTK's wrapped classes must be known before a filter crosses over, so that it
# arrives as its nearest wrapped VTK class (vtkPolyDataAlgorithm, ...).
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from . import _sketchbench as _sb
from ._sketchbench import *  # noqa: F401,F403  (the methods and error classes)
from ._sketchbench import (Error, InvalidArgumentError, describe_filter, filter_names)

__all__ = [n for n in dir(_sb) if not n.startswith("_")] + ["Pipeline", "filters", "filter_class"]


class Filter:
    """A SketchBench VTK filter.

    Each filter's class is a Python subclass of its nearest wrapped VTK class
    (vtkPolyDataAlgorithm, vtkImageAlgorithm, ...) whose instances are the C++
    vtkSb* filter itself, so it is a VTK algorithm in every respect
    (isinstance, SetInputConnection, GetOutputPort, AddObserver, passing it
    to any VTK method). Parameters are properties named as in the schema
    (`f.Iterations`), with VTK's Set/Get methods beside them; keywords to the
    constructor set them. Update() raises the filter's failure as its
    sketchbench error class and takes progress(fraction, message), which may
    return False to cancel.
    """

    _name = None
    _description = None
    _properties = ()

    def __new__(cls, *args, **properties):
        return _sb.wrap_filter(cls, cls._name)

    def __init__(self, **properties):
        for key, value in properties.items():
            self.set(key, value)

    def __setattr__(self, name, value):
        if name in type(self)._properties or hasattr(type(self), name):
            super().__setattr__(name, value)
        else:
            raise AttributeError(f"{self._name} has no property '{name}' (properties: {', '.join(type(self)._properties)})")

    def set(self, name, value):
        """Sets a property by its schema name ('MergeTolerance') or keyword ('merge_tolerance')."""
        _sb.set_property(self, self._property_name(name), value)
        return self

    def get(self, name):
        return _sb.get_property(self, self._property_name(name))

    def properties(self):
        """Every property's current value, by schema name."""
        return {name: _sb.get_property(self, name) for name in type(self)._properties}

    def reset(self):
        """Every property back to its schema default."""
        _sb.reset_properties(self)
        return self

    def Update(self, progress=None):
        _sb.update(self, progress)

    def set_session(self, session):
        """A sketchbench.Session or a session file, for the filters that read one."""
        _sb.set_session(self, session)
        return self

    @classmethod
    def _property_name(cls, name):
        if name in cls._properties:
            return name
        for spec in cls._description["properties"]:
            if spec["keyword"] == name:
                return spec["name"]
        raise InvalidArgumentError(
            f"{cls._name}: no property '{name}' (properties: {', '.join(cls._properties)})")

    def __repr__(self):
        values = ", ".join(f"{k}={v!r}" for k, v in self.properties().items())
        return f"sketchbench.{self._name}({values})"


def _property(spec):
    name = spec["name"]

    def fget(self):
        return _sb.get_property(self, name)

    def fset(self, value):
        _sb.set_property(self, name, value)

    return property(fget, fset, doc=spec["docstring"])


def _ports_doc(ports):
    return ", ".join(p["data_type"] + (" (optional)" if p["optional"] else "") + (" (repeatable)" if p["repeatable"] else "")
                     for p in ports) or "none"


def _make_filter_class(name):
    d = describe_filter(name)
    doc = [f"{d['display_name']}: {d['doc']}", f"Category: {d['category']}.",
           f"Inputs: {_ports_doc(d['inputs'])}. Outputs: {_ports_doc(d['outputs'])}.", "", "Properties:"]
    doc += ["    " + spec["name"] + ": " + spec["docstring"] for spec in d["properties"]]
    members = {"_name": name, "_description": d, "_properties": tuple(s["name"] for s in d["properties"]),
               "__doc__": "\n".join(doc) + "\n\n" + Filter.__doc__, "__module__": __name__}
    for spec in d["properties"]:
        members[spec["name"]] = _property(spec)
        members["Set" + spec["name"]] = (lambda n: lambda self, value: _sb.set_property(self, n, value))(spec["name"])
        members["Get" + spec["name"]] = (lambda n: lambda self: _sb.get_property(self, n))(spec["name"])
    base = type(_sb.new_filter(name))  # the nearest wrapped VTK class of the C++ filter
    return type(name, (Filter, base), members)


filters = {}
for _name in filter_names():
    filters[_name] = _make_filter_class(_name)
    globals()[_name] = filters[_name]
__all__ += list(filters)


def filter_class(name):
    """The Python class of a registered filter ('vtkSbMeshClean'); InvalidArgumentError names the known ones."""
    if name not in filters:
        describe_filter(name)  # raises, naming the filters
    return filters[name]


def _text(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


class Pipeline:
    """A pipeline graph as the workbench and `sketchbench pipeline run` keep it.

        p = sketchbench.Pipeline()
        man = p.add_file("datasets/cache/cgal/man.off")
        clean = p.add("vtkSbMeshClean", man, MergeTolerance=1e-6)
        p.add("vtkSbOccludingContours", clean, Azimuth=90)
        p.save("man.sbpipe"); p.save_project("man.sbproj")   # the workbench opens this
        outputs = p.run().outputs

    Inputs are node ids ("clean"), "id:port", or a list of them for a
    repeatable port; properties go by schema name or keyword and are checked
    against the filter's schema when added.
    """

    def __init__(self):
        self.nodes = []

    def _id(self, base):
        ids = {n["id"] for n in self.nodes}
        i, candidate = 1, base
        while candidate in ids:
            i += 1
            candidate = f"{base}{i}"
        return candidate

    def add_file(self, path, id=None):
        """A source node reading a mesh or image file; returns its id."""
        node_id = id or self._id(_os.path.splitext(_os.path.basename(path))[0] or "file")
        self.nodes.append({"id": node_id, "file": _os.path.abspath(path)})
        return node_id

    def add(self, filter, *inputs, id=None, session=None, **properties):
        """A filter node reading `inputs` (one per input port); returns its id."""
        cls = filter_class(filter)
        node = {"id": id or self._id(filter[5:].lower() if filter.startswith("vtkSb") else filter), "filter": filter}
        links = []
        for port in inputs:
            links.append([str(x) for x in port] if isinstance(port, (list, tuple)) else str(port))
        if links:
            node["inputs"] = links
        props = {cls._property_name(k): _text(v) for k, v in properties.items()}
        if props:
            node["properties"] = props
        if session is not None:
            node["session"] = _os.path.abspath(session)
        self.nodes.append(node)
        self.check()  # a bad property value or link is refused here, naming it
        return node["id"]

    def to_json(self):
        return _json.dumps({"format": "sketchbench-pipeline", "version": 1, "nodes": self.nodes}, indent=1)

    def check(self):
        """Ids, links, no cycle, known filters and property values; raises sketchbench errors naming the node."""
        _sb.check_pipeline(self.to_json(), _os.getcwd())

    def save(self, path):
        """A pipeline file (atomic), for `sketchbench pipeline run PATH`."""
        _sb.save_pipeline(self.to_json(), path)

    def save_project(self, path, title="Untitled", result=""):
        """A project file (atomic) that the workbench opens with this pipeline in its pipeline browser."""
        _sb.save_project(self.to_json(), _os.getcwd(), path, title, result)

    def run(self, progress=None):
        """Runs every node in order: .outputs (id -> VTK data objects, per port), .ms (id -> milliseconds)."""
        return _sb.run_pipeline(self.to_json(), _os.getcwd(), progress)
