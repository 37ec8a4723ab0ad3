#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Renders SVG files in a real browser (headless Chromium) and in librsvg (rsvg-convert) and
checks that the two pictures agree: same size, not blank, and nearly the same pixels (text is
antialiased differently, so a small share of pixels may differ).

check-render.py WORK_DIR FILE.svg...
"""
import os
import re
import subprocess
import sys

from PIL import Image, ImageChops, ImageFilter

# Share of pixels whose grey level may differ by more than a quarter of the range, after a
# small blur (glyph outlines and antialiasing differ between the renderers; a layer drawn by
# one and not the other, a wrong size or a misplaced group moves thousands of pixels).
MAX_DIFFERENT = 0.01


def size_of(svg_text):
    m = re.search(r'<svg[^>]*\bwidth="([0-9.]+)"[^>]*\bheight="([0-9.]+)"', svg_text)
    if not m:
        raise SystemExit("no width/height on the <svg> element")
    return round(float(m.group(1))), round(float(m.group(2)))


def grey(path, size):
    image = Image.open(path).convert("RGB")
    if image.size != size:
        # Chromium's screenshot is the window; the picture is at its top left.
        image = image.crop((0, 0, size[0], size[1]))
    return image.convert("L").filter(ImageFilter.BoxBlur(1))


def main():
    work, files = sys.argv[1], sys.argv[2:]
    os.makedirs(work, exist_ok=True)
    failed = False
    for svg in files:
        with open(svg, encoding="utf-8") as f:
            width, height = size_of(f.read())
        base = os.path.join(work, os.path.basename(svg))
        rsvg_png, chrome_png = base + ".rsvg.png", base + ".chromium.png"
        subprocess.run(["rsvg-convert", "--width", str(width), "--height", str(height), "-o", rsvg_png, svg],
                       check=True)
        subprocess.run(["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                        "--no-first-run", "--hide-scrollbars", "--user-data-dir=" + os.path.join(work, "chromium-profile"),
                        "--force-device-scale-factor=1", f"--window-size={width},{height}",
                        f"--screenshot={chrome_png}", "file://" + os.path.abspath(svg)],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120)
        a, b = grey(rsvg_png, (width, height)), grey(chrome_png, (width, height))
        if a.size != b.size:
            print(f"FAIL {svg}: sizes {a.size} (rsvg) and {b.size} (chromium)")
            failed = True
            continue
        histogram = a.histogram()
        if max(histogram) > 0.995 * width * height:
            print(f"FAIL {svg}: the rsvg picture is one flat colour")
            failed = True
            continue
        diff = ImageChops.difference(a, b).point(lambda v: 255 if v > 64 else 0)
        share = diff.histogram()[255] / (width * height)
        verdict = "ok" if share <= MAX_DIFFERENT else "FAIL"
        print(f"{verdict} {svg}: {width} x {height}, {share:.4%} of pixels differ")
        failed = failed or share > MAX_DIFFERENT
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
