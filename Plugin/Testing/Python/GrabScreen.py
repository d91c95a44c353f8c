"""Saves the whole X screen ($DISPLAY) as a PNG (the ParaView GUI screenshot) and checks the
render view's image: the CPU-shaded torus is grey (R = G = B) where the view shows it."""
import os
import sys

from PIL import ImageGrab
import numpy as np

screen = ImageGrab.grab(xdisplay=os.environ["DISPLAY"])
# Palette-reduced copy for the documentation (< 300 KB).
screen.convert("RGB").quantize(colors=128).save(sys.argv[1], optimize=True)
view = np.asarray(ImageGrab.Image.open(sys.argv[2]).convert("RGB")).astype(int)
grey = (view[:, :, 0] == view[:, :, 1]) & (view[:, :, 1] == view[:, :, 2]) & (view[:, :, 0] > 40)
print("grey (CPU-shaded) pixels in the view: %d" % grey.sum())
sys.exit(0 if grey.sum() > 5000 else 1)
