"""Presses the window's buttons by their names through AT-SPI, as a screen reader's user
would: `python3 atspi_press.py NAME|@SECONDS …` — each NAME (`+` for a space) is pressed (the first button or check box
of the application `acmlab` with that accessible name, waited for up to 20 s), each @SECONDS
waits. Needs the session's accessibility bus (book/tools/pictures.sh starts one) and Debian's
python3-pyatspi."""

import sys
import time

import pyatspi


def find(node, name, depth=0):
    if depth > 40:
        return None
    try:
        if node.name == name and node.getRoleName() in ("push button", "check box", "toggle button"):
            return node
        children = [node.getChildAtIndex(i) for i in range(node.childCount)]
    except Exception:
        return None
    for child in children:
        if child is not None:
            hit = find(child, name, depth + 1)
            if hit is not None:
                return hit
    return None


def app():
    desktop = pyatspi.Registry.getDesktop(0)
    for i in range(desktop.childCount):
        a = desktop.getChildAtIndex(i)
        if a is not None and a.name == "acmlab":
            return a
    return None


def press(name):
    deadline = time.time() + 20
    while time.time() < deadline:
        a = app()
        button = find(a, name) if a is not None else None
        if button is not None:
            button.queryAction().doAction(0)
            return
        time.sleep(0.5)
    sys.exit(f"no button {name!r} in the window")


for step in sys.argv[1:]:
    if step.startswith("@"):
        time.sleep(float(step[1:]))
    else:
        press(step.replace("+", " "))
