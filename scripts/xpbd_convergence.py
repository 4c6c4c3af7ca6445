#!/usr/bin/env python3
# The xpbd drapes against the verlet ones after 4 s, for 5 to 60 substeps a
# frame (docs/solvers.md): PYTHONPATH=build/python python3 scripts/xpbd_convergence.py
import json, sys, numpy as np
import os
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
import clothsim
clothsim_default = 8  # the xpbd solver's substeps for the seed scenes (xpbd_min_substeps)
for name in ('pinned2', 'pinned4', 'sphere'):
    base = json.load(open(os.path.join(root, 'scene', name + '.json')))
    v = clothsim.load(dict(base)); v.run(360); pv = v.positions
    for steps in (5, 8, 10, 20, 30, 60):
        d = dict(base); d['solver'] = 'xpbd'
        if steps != clothsim_default:
            d['simulation_steps'] = steps
            d['cloth'] = dict(base['cloth'])
            keep = 1 - base['cloth']['damping'] / 100
            d['cloth']['damping'] = 100 * (1 - keep ** (30 / steps))  # the same share per second
            if 'sphere' in base:  # and the friction's share of the sliding, as the solver converts it
                d['sphere'] = dict(base['sphere'])
                d['sphere']['friction'] = 1 - (1 - base['sphere']['friction']) ** (30 / steps)
        x = clothsim.load(d)
        x.run(360)
        dist = np.linalg.norm(x.positions - pv, axis=1)
        print(f"{name} substeps {steps}: rms {100*np.sqrt((dist**2).mean()):.2f} cm, max {100*dist.max():.2f} cm, centroid {100*np.linalg.norm(x.positions.mean(0)-pv.mean(0)):.2f} cm", flush=True)
