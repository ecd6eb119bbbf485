# A standing wave (first sloshing mode) in a closed tank, L = 1 m, d = 0.5 m, released from
# rest with the surface z = d + a cos(pi x / L). Linear theory: eta(x, t) = a cos(kx) cos(wt),
# k = pi / L, w^2 = g k tanh(k d) (T = 1.18 s). The SPH Wave Gauge hydrographs over all time
# steps must follow it: the mode's shape (antinodes in antiphase, a node in the middle), its
# period and its cosine time history. a is the amplitude the particle lattice actually starts
# with (the gauges at t = 0), since a dp = 0.02 m lattice rounds the 0.03 m initial cosine.
import math
import sphtest as T
from paraview.simple import *

a_ = T.args()
T.load(a_, globals())
import os
path = os.path.join(a_.source_dir, "tests", "pvbatch", "scenes", "sloshing.json")
sc = T.read_json(path)
L, d, g = 1.0, 0.5, 9.81
k = math.pi / L
w = math.sqrt(g * k * math.tanh(k * d))
period = 2 * math.pi / w
src = SPHFlume(SceneFile=path, Backend="cpu", Threads=1)
hydro = SPHWaveGauge(Input=src, ComputeOverAllTimeSteps=1)
hydro.UpdatePipeline()
h = T.table_columns(hydro.GetClientSideObject().GetOutputDataObject(0))
t = h["time"]
T.check(len(t) == 37 and abs(t[-1] - 1.8) < 1e-12, "hydrographs over the 37 output times to 1.8 s")
x = {g_["name"]: g_["x"] for g_ in sc["gauges"]}
left = [v - d for v in h["left"]]
right = [v - d for v in h["right"]]
middle = [v - d for v in h["middle"]]
sc_a = 0.03  # the scene's initial cosine amplitude (tests/pvbatch/scenes/sloshing.json)
a = left[0] / math.cos(k * x["left"])
T.check(0.5 * 0.03 < a <= 0.03 + 1e-3, "the lattice starts with a mode amplitude of %.4f m (the cosine's 0.03 m, rounded to the lattice)" % a)

# Period from the zero crossings of the left antinode.
cross = [t[i - 1] + (t[i] - t[i - 1]) * left[i - 1] / (left[i - 1] - left[i])
         for i in range(1, len(t)) if (left[i - 1] > 0) != (left[i] > 0)]
T.check(len(cross) >= 3, "the left gauge crosses the still level %d times" % len(cross))
measured = 2 * (cross[-1] - cross[0]) / (len(cross) - 1)
T.check(abs(measured - period) <= 0.10 * period,
        "sloshing period %.3f s within 10 %% of linear theory's %.3f s (%+.1f %%)" % (measured, period, 100 * (measured / period - 1)))
analytic = [a * math.cos(k * x["left"]) * math.cos(w * ti) for ti in t]
corr = sum(p * q for p, q in zip(left, analytic)) / math.sqrt(sum(p * p for p in left) * sum(q * q for q in analytic))
T.check(corr > 0.9, "the left gauge follows a cos(kx) cos(wt): correlation %.3f > 0.9" % corr)
anti = max(abs(p + q) for p, q in zip(left, right)) / a
T.check(anti < 0.5, "left and right antinodes move in antiphase (|eta_l + eta_r| <= %.2f a)" % anti)
node = max(abs(m) for m in middle) / a
T.check(node < 0.35, "the middle is a node (|eta| <= %.2f a)" % node)
amp = max(abs(p) for p in left[len(t) // 2:]) / (sc_a * math.cos(k * x["left"]))
T.check(0.6 < amp <= 1.05, "over the second half the left amplitude is %.2f of the initial cosine's: no growth, damping under 40 %%" % amp)
