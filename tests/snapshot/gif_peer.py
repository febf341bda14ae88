#!/usr/bin/python3
"""An independent decoder of gimbal-lab's GIFs: PIL (Debian's python3-pil).

    gif_peer.py ANIMATION.gif FRAMES_DIR

prints one JSON object: the GIF's frame count, size, per-frame durations (ms), loop count
(null when it plays once) and, for each frame, its PSNR in dB against FRAMES_DIR's
frame-NNNN.png (the same sweep written as PNGs), both decoded by PIL.
"""
import json
import math
import sys

from PIL import Image, ImageChops, ImageSequence, ImageStat


def psnr(a, b):
    diff = ImageChops.difference(a, b)
    mse = sum(v * v for v in ImageStat.Stat(diff).rms) / 3  # rms per channel, squared, averaged
    return math.inf if mse == 0 else 10 * math.log10(255 * 255 / mse)


def main(gif_path, frames_dir):
    gif = Image.open(gif_path)
    result = {"frames": gif.n_frames, "width": gif.width, "height": gif.height,
              "loop": gif.info.get("loop"), "durations": [], "psnr": []}
    for i, frame in enumerate(ImageSequence.Iterator(gif)):
        result["durations"].append(frame.info.get("duration"))
        png = Image.open(f"{frames_dir}/frame-{i:04d}.png").convert("RGB")
        value = psnr(frame.convert("RGB"), png)
        result["psnr"].append(None if math.isinf(value) else round(value, 2))
    print(json.dumps(result))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
