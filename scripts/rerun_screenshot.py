#!/usr/bin/env python
"""Regenerate the README's rerun viewer screenshot (docs/rerun_viewer.png) on a machine with no screen.

    python scripts/rerun_screenshot.py [OUT.png] [--time S] [--width PX]

Flies SY250 around ``square`` with a :class:`racemj.viz.RerunObserver` recording to a temporary
``.rrd`` (with the blueprint built in code), opens it in a *headless* rerun viewer (rerun-sdk 0.41's
``ViewerClient.spawn(headless=True)``: no window, no X server), hides the side and top panels so the
blueprint's views fill the frame, puts the time cursor at ``--time`` seconds of ``sim_time``, and saves
the viewer's screenshot, scaled to ``--width`` pixels and reduced to a 256-colour PNG.

Needs a Vulkan driver: on a CPU-only Debian/Ubuntu machine Mesa's software one, lavapipe
(``apt-get install mesa-vulkan-drivers``); the viewer then warns "Software rasterizer detected",
which is fine for a still. (wgpu's GL backend on Mesa 22 llvmpipe fails: "Adapter does not support
drawing to texture format R32Float".) A one-off documentation figure: not part of the tests or CI.
"""

from __future__ import annotations

import argparse
import os
import shutil
import socket
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _viewer_exe() -> str:
    exe = Path(sys.executable).parent / "rerun"
    found = str(exe) if exe.is_file() else shutil.which("rerun")
    if found is None:
        sys.exit("rerun_screenshot: the `rerun` viewer program was not found (pip install rerun-sdk)")
    return found


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", nargs="?", default=str(ROOT / "docs" / "rerun_viewer.png"))
    ap.add_argument("--time", type=float, default=10.3, help="time cursor, s of sim_time (default 10.3: "
                                                             "final approach to gate 1, near the 3D view's eye)")
    ap.add_argument("--width", type=int, default=1440, help="width of the saved PNG, px (viewer: 1920x1080)")
    ap.add_argument("--airframe", default="SY250")
    ap.add_argument("--track", default="square")
    args = ap.parse_args(argv)

    os.environ.setdefault("XDG_RUNTIME_DIR", tempfile.mkdtemp(prefix="xdg-"))  # quiets the viewer's warning
    from PIL import Image
    from rerun.experimental import ViewerClient

    from racemj.sim.runner import fly
    from racemj.tracks import load_track
    from racemj.vehicle import load_vehicle
    from racemj.viz import RerunObserver

    with tempfile.TemporaryDirectory() as tmp:
        rrd, raw = Path(tmp) / "lap.rrd", Path(tmp) / "raw.png"
        fly(load_vehicle(args.airframe), load_track(args.track), observers=(RerunObserver(save=rrd),))
        viewer = ViewerClient.spawn(headless=True, port=_free_port(), hide_welcome_screen=True,
                                    executable_path=_viewer_exe())
        try:
            store = viewer.open(str(rrd)).store_ids[0]
            for _ in range(100):  # the initial load; a lap's .rrd takes well under a second
                if not viewer.get_state().loading:
                    break
                time.sleep(0.1)
            # panel toggles act on what is on screen, so only once the recording is shown
            for command in ("ui.toggle_blueprint_panel", "ui.toggle_selection_panel", "ui.toggle_top_panel"):
                viewer.run_command(command)
            viewer.set_time("sim_time", duration=args.time, play_state="paused", recording=store)
            time.sleep(2.0)  # let the software rasterizer paint a few frames (views settle their layout)
            viewer.save_screenshot(str(raw))
        finally:
            viewer.quit()
        img = Image.open(raw).convert("RGB")
        img = img.resize((args.width, round(img.height * args.width / img.width)), Image.LANCZOS)
        img.quantize(256, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE).save(args.out, optimize=True)
    print(f"wrote {args.out} ({Path(args.out).stat().st_size / 1e3:.0f} kB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
