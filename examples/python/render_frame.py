#!/usr/bin/env python3
"""A rendered frame: the mechanism 1.2 s into a 2-Hz burst, with the springs coloured by
their load, as a PNG and as a numpy array (H × W × 4, uint8).

    python examples/python/render_frame.py [frame.png]
"""
import sys

import acmlab

image = acmlab.render(time=1.2, width=800, height=450, frequency=2.0, cycles=5, springs=True)
pixels = image.to_numpy()
print(image, pixels.shape, pixels.dtype)
out = sys.argv[1] if len(sys.argv) > 1 else "frame.png"
image.save(out)
print(f"frame → {out}")
