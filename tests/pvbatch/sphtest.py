"""Shared helpers for the pvbatch tests of the SPHFlume plugin.

Every test script is run as: pvbatch TEST.py --plugin SPHFlume.so --source-dir REPO
[--cli sphflume] [--data DIR] [--out DIR]. A failed check raises, so pvbatch exits non-zero.
"""
import argparse
import json
import math
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin

SKIP = 77  # CTest SKIP_RETURN_CODE


def args():
    p = argparse.ArgumentParser()
    p.add_argument("--plugin", required=True)
    p.add_argument("--source-dir", required=True)
    p.add_argument("--cli", default="")
    p.add_argument("--data", default="")
    p.add_argument("--out", default="")
    p.add_argument("--pvbatch", default="pvbatch")
    a, _ = p.parse_known_args(sys.argv[1:])
    return a


def load(a, ns):
    LoadPlugin(a.plugin, remote=False, ns=ns)


def white_render_view(size, time):
    """A render view of size pixels at time with a plain white background (the screenshot tests
    classify pixels by colour)."""
    from paraview.simple import CreateView
    view = CreateView("RenderView")
    view.ViewSize = list(size)
    view.ViewTime = time
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:  # older ParaView: no palette
        pass
    return view


def scene(a, name):
    return os.path.join(a.source_dir, "states", "scenes", name + ".json")


def read_json(path):
    with open(path) as f:
        return json.load(f)


def output(proxy, t, port=0):
    """Updates proxy at time t and returns its output port's data object (builtin session:
    the VTK object itself, no copy)."""
    proxy.UpdatePipeline(t)
    return proxy.GetClientSideObject().GetOutputDataObject(port)


def info(proxy, name):
    """An information-only property of the source (KeptFrames, RunStarts, SimulationTime)."""
    proxy.UpdatePropertyInformation()
    return proxy.GetProperty(name).GetData()


def table_columns(table):
    """{name: [values]} of a vtkTable."""
    out = {}
    for c in range(table.GetNumberOfColumns()):
        col = table.GetColumn(c)
        out[table.GetColumnName(c)] = [col.GetValue(r) for r in range(col.GetNumberOfTuples())]
    return out


def point_array(data, name):
    a = data.GetPointData().GetArray(name)
    if a is None:
        raise AssertionError("point array %s missing" % name)
    n, k = a.GetNumberOfTuples(), a.GetNumberOfComponents()
    if k == 1:
        return [a.GetValue(i) for i in range(n)]
    return [a.GetTuple(i) for i in range(n)]


def field(data, name):
    fd = data.GetFieldData()
    a = fd.GetAbstractArray(name)
    if a is None:
        raise AssertionError("field array %s missing" % name)
    return a.GetValue(0)


class ErrorLog:
    """Collects the vtkErrorMacro messages of the proxies it listens to (listen before setting
    properties: setting them already asks for the pipeline information)."""

    def __init__(self):
        from vtkmodules.util.misc import calldata_type
        from vtkmodules.util.vtkConstants import VTK_STRING
        self.heard = []

        @calldata_type(VTK_STRING)
        def on_error(obj, event, message):
            self.heard.append(message)
            print("error event:", " ".join(message.strip().splitlines()[1:])[:400])

        self.on_error = on_error

    def listen(self, proxy):
        proxy.GetClientSideObject().AddObserver("ErrorEvent", self.on_error)
        return proxy

    def said(self):
        """The messages heard since the last call."""
        text = "\n".join(self.heard)
        del self.heard[:]
        return text


def check(cond, message):
    if not cond:
        raise AssertionError(message)
    print("ok:", message)


def close(a, b, rel=None, abs_=None):
    if rel is not None:
        return abs(a - b) <= rel * abs(b)
    return abs(a - b) <= abs_


def isnan(x):
    return isinstance(x, float) and math.isnan(x)
