"""A stand-in for ParaView's paraview.simple, for the tests of DIR/view.py
(src/tests/test_view.py, test_tour.py): every proxy made, property set and
call is recorded, and written as JSON to $VIEW_LOG when the script ends.
ParaView itself cannot be installed beside libvtk9-dev on Debian 12."""
import json, os
calls = []
class Proxy:
    def __init__(self, kind, **kw):
        object.__setattr__(self, "kind", kind)
        object.__setattr__(self, "props", dict(kw))
        calls.append([kind, {k: repr(v) for k, v in kw.items()}])
    def __setattr__(self, k, v):
        self.props[k] = v
        calls.append(["set", self.kind, k, v])
    def __getattr__(self, k):
        if k in self.props:
            return self.props[k]
        if k == "TimestepValues":
            return [0.0, 1.0]
        return lambda *a, **kw: calls.append([self.kind + "." + k, [repr(x) for x in a]])
def _proxy(kind):
    return lambda *a, **kw: Proxy(kind, **kw)
PVDReader = _proxy("PVDReader"); Text = _proxy("Text"); AnnotateTimeFilter = _proxy("AnnotateTimeFilter")
def GetActiveViewOrCreate(name): return Proxy("view")
def Show(source, view): return Proxy("display:" + source.kind)
def ColorBy(display, what): calls.append(["ColorBy", list(what)])
def GetColorTransferFunction(name): return Proxy("lut:" + name)
def GetScalarBar(lut, view): return Proxy("bar")
def GetAnimationScene(): return Proxy("scene")
def Render(view): calls.append(["Render"])
def SaveScreenshot(name, view, **kw): calls.append(["SaveScreenshot", name])
import atexit
atexit.register(lambda: open(os.environ["VIEW_LOG"], "w").write(json.dumps(calls, default=repr)))
