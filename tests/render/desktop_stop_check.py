#!/usr/bin/python3
"""Stop as a carer gives it, on a real desktop: the installed-style app runs under Xvfb at 1280x800
with a window manager (openbox), washes, File > Save routine as... is opened with its shortcut, and
the red STOP button is found on a screenshot (by its colour, as a person finds it by eye) and
clicked with xdotool. The check fails unless the engine reports the stop within 1 s of the click
while the dialog is still open. Screenshots go to ARTIFACTS (the carer's guide shows them).

usage: desktop_stop_check.py BATHASSIST ARTIFACTS_DIR
"""
import os
import queue
import shutil
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np
from matplotlib import image as mpimg

STOP_RGB = (0xC6, 0x28, 0x28)  # the STOP button's background (widgets/main_window.cpp)


def fail(msg):
    print(f"desktop_stop_check: FAIL: {msg}", flush=True)
    sys.exit(1)


def screenshot(display, path):
    subprocess.run(["import", "-display", display, "-window", "root", path], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def find_stop(path):
    """Centre of the largest blob of STOP red on the screen, or None."""
    img = mpimg.imread(path)
    rgb = (img[..., :3] * 255.0 if img.dtype != np.uint8 else img[..., :3]).astype(np.int32)
    mask = (np.abs(rgb - np.array(STOP_RGB)).sum(axis=2) < 40)
    if mask.sum() < 2000:  # the button is 260x76 at least; a few red pixels are not it
        return None
    ys, xs = np.nonzero(mask)
    return int(np.median(xs)), int(np.median(ys)), int(mask.sum())


def window_ids(display, name):
    r = subprocess.run(["xdotool", "search", "--onlyvisible", "--name", name], env=dict(os.environ, DISPLAY=display),
                       capture_output=True, text=True)
    return [w for w in r.stdout.split() if w]


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    app, artifacts = sys.argv[1], sys.argv[2]
    os.makedirs(artifacts, exist_ok=True)
    for tool in ("Xvfb", "openbox", "xdotool", "import"):
        if not shutil.which(tool):
            fail(f"{tool} is not installed (scripts/install-deps installs it)")
    display = f":{40 + os.getpid() % 200}"
    home = tempfile.mkdtemp(prefix="bath-desktop-")
    env = dict(os.environ, DISPLAY=display, HOME=home, QT_QPA_PLATFORM="xcb", LIBGL_ALWAYS_SOFTWARE="1",
               BATH_DEBUG_EVENTS="1", BATH_SESSIONS_DB=os.path.join(home, "sessions.db"),
               XDG_CONFIG_HOME=os.path.join(home, ".config"))
    env.pop("BATH_TEST_NO_DIALOGS", None)
    procs = []
    try:
        procs.append(subprocess.Popen(["Xvfb", display, "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        time.sleep(1.0)
        procs.append(subprocess.Popen(["openbox"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        time.sleep(1.0)
        bath = subprocess.Popen([app, "--camera", "sim:box-static", "--arm", "sim", "--start"], env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1)
        procs.append(bath)
        lines = queue.Queue()

        def reader():
            for line in bath.stdout:
                lines.put((time.monotonic(), line.rstrip("\n")))

        threading.Thread(target=reader, daemon=True).start()

        def wait_for(text, timeout_s):
            end = time.monotonic() + timeout_s
            while time.monotonic() < end:
                try:
                    t, line = lines.get(timeout=0.1)
                except queue.Empty:
                    continue
                if text in line:
                    return t, line
            return None

        if not wait_for("started the routine", 90):
            fail("the app never started washing (--start)")
        if not wait_for("engine: start", 10):
            fail("the engine did not report the start")
        time.sleep(2.0)  # washing now
        main_ids = window_ids(display, "Bath assistant")
        if not main_ids:
            fail("no main window on the screen")
        subprocess.run(["xdotool", "windowactivate", "--sync", main_ids[0]], env=env, check=False)
        subprocess.run(["xdotool", "key", "--clearmodifiers", "ctrl+shift+s"], env=env, check=True)
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and not window_ids(display, "Save routine"):
            time.sleep(0.2)
        if not window_ids(display, "Save routine"):
            screenshot(display, os.path.join(artifacts, "desktop-stop-no-dialog.png"))
            fail("File > Save routine as... did not open with Ctrl+Shift+S")
        time.sleep(0.5)
        before = os.path.join(artifacts, "desktop-stop-save-dialog-open.png")
        screenshot(display, before)
        stop = find_stop(before)
        if not stop:
            fail(f"no STOP button visible on the screen ({before})")
        x, y, area = stop
        # Drain what came before the click.
        while not lines.empty():
            lines.get_nowait()
        clicked = time.monotonic()
        subprocess.run(["xdotool", "mousemove", "--sync", str(x), str(y), "click", "1"], env=env, check=True)
        got = wait_for("engine: stop pressed", 5)
        if not got:
            fail("clicking STOP while the save dialog was open did not stop the arm")
        latency = got[0] - clicked
        still_open = bool(window_ids(display, "Save routine"))
        time.sleep(1.0)
        after = os.path.join(artifacts, "desktop-stop-after-click.png")
        screenshot(display, after)
        print(f"desktop_stop_check: STOP at ({x}, {y}), {area} px; engine stopped {latency * 1000:.0f} ms after the "
              f"click; save dialog still open: {still_open}", flush=True)
        if latency > 1.0:
            fail(f"the stop took {latency:.2f} s (limit 1 s)")
        if not still_open:
            fail("the save dialog closed: the click went to the dialog, not to STOP")
        return 0
    finally:
        for p in reversed(procs):
            p.terminate()
            try:
                p.wait(timeout=5)
            except subprocess.TimeoutExpired:
                p.kill()
        shutil.rmtree(home, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
