"""solve_probe in a chosen world: python probe.py RAMP SKILL SHARE N"""
import sys
sys.path.insert(0, "/work/main"); sys.path.insert(0, "/work/main/docs/results")
import solve_probe
from sim.config import load_config
import sim.scene as sc
ramp = int(sys.argv[1])
cfg = load_config()
cfg = cfg.model_copy(update={"physics": cfg.physics.model_copy(update={"ramp": ramp})})
orig = sc.DeskScene.__init__
def init(self, config=None, **kw):
    orig(self, config or cfg, **kw)
solve_probe.DeskScene.__init__ = init
solve_probe.main(sys.argv[2], float(sys.argv[3]), int(sys.argv[4]))
