#!/usr/bin/env python3
"""Browser tests of `cndt view`: the pages of small simulated maps, loaded
in headless Chromium (software WebGL) and checked from what is rendered and
shown.

  test_viewer.py make-maps --cndt CNDT --work DIR [--scans N]
      simulates the lifelong street, maps traversal 00 (a.ot), updates it
      with 01 (b.ot), exports both as PLY and writes the pages single.html
      (a.ot) and diff.html (a.ot -> b.ot); the CLI's output goes to *.txt
  test_viewer.py pages --work DIR      both pages, in one browser
  test_viewer.py single --work DIR     the one-map page
  test_viewer.py diff --work DIR [--screenshot PNG]   the two-map page

Exit status 0 when every check passes, 1 when one fails, 77 (ctest's skip)
when there is no Chromium. The references are independent of the page: the
simulator's ground truth (objects.csv, boxes.csv), the cells as `cndt
export` writes them to PLY, SemanticKITTI's colour table, and the counts
`cndt view` prints.
"""

import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import time
from collections import Counter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from chromium import BrowserError, Chromium, decode_png, find_chromium  # noqa: E402

SKIP = 77
CAR_CLASS = 10
CAR_RGB = (100, 150, 245)      # SemanticKITTI's car colour (its table lists b,g,r = 245,150,100)
REMOVED_RGB = (235, 50, 50)    # the page's colour of removed cells
BACKGROUND = (21, 23, 28)      # the page's clear colour, #15171c
WIDTH, HEIGHT = 1000, 700


def run(cmd):
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({done.returncode}):\n{done.stderr}")
    return done.stdout


# ---- maps ------------------------------------------------------------------------
def make_maps(cndt, work, scans):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    sim = os.path.join(work, "sim")
    p = lambda name: os.path.join(work, name)  # noqa: E731
    run([cndt, "sim", "--preset", "lifelong", "--scans", str(scans), "--seed", "1", "-o", sim, "-q"])
    run([cndt, "map", f"{sim}/sequences/00", "-o", p("a.ot"), "-q"])
    run([cndt, "map", f"{sim}/sequences/01", "--update", p("a.ot"), "-o", p("b.ot"), "-q"])
    for name in ("a", "b"):
        run([cndt, "export", p(f"{name}.ot"), "-o", p(f"{name}.ply"), "--ascii", "-q"])
    with open(p("single.txt"), "w") as f:
        f.write(run([cndt, "view", p("a.ot"), "-o", p("single.html")]))
    with open(p("diff.txt"), "w") as f:
        f.write(run([cndt, "view", p("a.ot"), p("b.ot"), "-o", p("diff.html")]))
    # The scans are not needed any more; the ground truth is.
    for seq in ("00", "01"):
        for sub in ("velodyne", "labels"):
            shutil.rmtree(f"{sim}/sequences/{seq}/{sub}", ignore_errors=True)


def read_ply(path):
    cells = []
    with open(path) as f:
        names = []
        for line in f:
            if line.startswith("property"):
                names.append(line.split()[-1])
            if line.strip() == "end_header":
                break
        for line in f:
            values = line.split()
            cell = dict(zip(names, values))
            cells.append({"x": float(cell["x"]), "y": float(cell["y"]), "z": float(cell["z"]),
                          "label": int(cell["label"]), "cluster": int(cell["cluster"]),
                          "occupancy": float(cell["occupancy"])})
    return cells


def key_of(cell, res):
    """OctoMap's coordToKey of the cell's point (its mean lies in the cell)."""
    return tuple(int(math.floor(cell[a] * (1.0 / res))) + 32768 for a in "xyz")


def centre_of(key, res):
    return tuple((k - 32768 + 0.5) * res for k in key)


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def inside_box(point, box, margin=0.2):
    dx, dy = point[0] - float(box["cx"]), point[1] - float(box["cy"])
    yaw = float(box["yaw"])
    u = math.cos(yaw) * dx + math.sin(yaw) * dy
    v = -math.sin(yaw) * dx + math.cos(yaw) * dy
    return (abs(u) <= float(box["length"]) / 2 + margin and abs(v) <= float(box["width"]) / 2 + margin
            and abs(point[2] - float(box["cz"])) <= float(box["height"]) / 2 + margin)


def cli_count(text, field):
    match = re.search(rf"^{field}:\s+(\d+) cells", text, re.M)
    if not match:
        raise AssertionError(f"`cndt view` printed no '{field}:' line:\n{text}")
    return int(match.group(1))


# ---- checks ---------------------------------------------------------------------
class Checks:
    def __init__(self):
        self.failed = 0

    def run(self, name, check):
        start = time.monotonic()
        try:
            check()
            print(f"[  OK  ] {name} ({time.monotonic() - start:.1f} s)")
        except Exception as e:  # every failure is reported, the next check still runs
            self.failed += 1
            print(f"[ FAIL ] {name}: {e}")


def expect(condition, message):
    if not condition:
        raise AssertionError(message)


def close_rgb(a, b, tolerance=8):
    return all(abs(x - y) <= tolerance for x, y in zip(a, b))


class Page:
    def __init__(self, browser, path):
        self.b = browser
        browser.open("file://" + os.path.abspath(path))
        browser.wait_for("window.cndtViewer && (window.cndtViewer.ready || window.cndtViewer.error)", 90)
        error = browser.evaluate("window.cndtViewer.error || ''")
        expect(not error, f"the page failed: {error}\n" + "\n".join(browser.console()))
        self.header = browser.evaluate("window.cndtViewer.header")
        self.res = self.header["maps"][0]["resolution"]

    def js(self, expression):
        return self.b.evaluate(expression)

    def render(self):
        self.js("window.cndtViewer.render()")

    def project(self, point):
        return self.js(f"window.cndtViewer.project([{point[0]}, {point[1]}, {point[2]}])")

    def screenshot(self, clip=None, scale=1.0):
        return decode_png(self.b.screenshot(clip, scale))

    def look_down_at(self, point, distance=12.0):
        self.js(f"window.cndtViewer.setView({{target: [{point[0]}, {point[1]}, {point[2]}], distance: {distance}, "
                "azimuth: -90, elevation: 90})")

    def pixel(self, point):
        """The most common colour in the 5 x 5 pixels around the projection of `point`."""
        self.render()
        x, y = self.project(point)
        xi, yi = int(round(x)), int(round(y))
        expect(2 <= xi < WIDTH - 2 and 2 <= yi < HEIGHT - 2, f"{point} projects outside the page, to ({x:.0f}, {y:.0f})")
        _, _, rows = self.screenshot((xi - 2, yi - 2, 5, 5))
        return Counter(p for row in rows for p in row).most_common(1)[0][0], (xi, yi)

    def inspector(self):
        return self.js("""Object.fromEntries([...document.querySelectorAll('#inspector:not([hidden]) [data-field]')]
                          .map(e => [e.dataset.field, e.querySelector('td') ? e.querySelector('td').textContent
                                                                           : e.textContent]))""")


def topmost_car_cell(work, cells, res):
    """A cell on the roof of the parked car with the most cells in a.ot: the
    highest cell of its column below the car's top, labelled car, nearest to
    the car's centre. Returns (cell, key, clip_top)."""
    objects = read_csv(f"{work}/sim/sequences/00/objects.csv")
    boxes = read_csv(f"{work}/sim/sequences/00/boxes.csv")
    parked = {int(o["instance"]) for o in objects if int(o["class_id"]) == CAR_CLASS and o["status"] == "static"}
    first_box = {}
    for b in boxes:
        first_box.setdefault(int(b["instance"]), b)
    best = None
    for instance in parked:
        box = first_box.get(instance)
        if not box:
            continue
        mine = [c for c in cells if c["label"] == CAR_CLASS | instance << 16 and inside_box((c["x"], c["y"], c["z"]), box)]
        if not best or len(mine) > len(best[1]):
            best = (box, mine)
    expect(best and len(best[1]) >= 10, "no parked car with 10 cells or more in a.ot")
    box, car_cells = best
    clip_top = float(box["cz"]) + float(box["height"]) / 2 + 0.3
    columns = {}
    for c in cells:
        k = key_of(c, res)
        if centre_of(k, res)[2] <= clip_top:
            top = columns.get(k[:2])
            if top is None or k[2] > top[1][2]:
                columns[k[:2]] = (c, k)
    candidates = [columns[key_of(c, res)[:2]] for c in car_cells]
    candidates = [(c, k) for c, k in candidates if c["label"] & 0xFFFF == CAR_CLASS]
    expect(candidates, "the car has no roof cell that is the top of its column")
    cx, cy = float(box["cx"]), float(box["cy"])
    cell, key = min(candidates, key=lambda ck: (ck[0]["x"] - cx) ** 2 + (ck[0]["y"] - cy) ** 2)
    return cell, key, clip_top


def check_single(work, browser):
    checks = Checks()
    page = Page(browser, f"{work}/single.html")
    res = page.res
    cells = read_ply(f"{work}/a.ply")

    def not_blank():
        page.render()
        # Right of the panel, above the key list, at a quarter of the resolution.
        _, _, rows = page.screenshot((290, 0, WIDTH - 290, HEIGHT - 180), 0.25)
        region = [p for row in rows for p in row]
        drawn = [p for p in region if not close_rgb(p, BACKGROUND, 30)]
        expect(len(drawn) > 0.01 * len(region), f"only {len(drawn)} of {len(region)} pixels differ from the background")
        expect(len(set(drawn)) >= 10, f"only {len(set(drawn))} distinct colours drawn")
        drawn_boxes = page.js("window.cndtViewer.counts().drawn")
        expect(drawn_boxes > 0, "the page says it draws no boxes")

    def framed():
        view = page.js("window.cndtViewer.view()")
        expect(20 <= view["elevation"] <= 80, f"the start view is edge-on or straight down: {view}")
        bounds = page.js("window.cndtViewer.bounds()")
        centre = [(bounds["min"][a] + bounds["max"][a]) / 2 for a in range(3)]
        x, y = page.project(centre)
        expect(280 < x < WIDTH and 0 < y < HEIGHT, f"the map's centre is at ({x:.0f}, {y:.0f}), not in view")

    roof, roof_key, clip_top = topmost_car_cell(work, cells, res)
    roof_centre = centre_of(roof_key, res)
    roof_top = (roof_centre[0], roof_centre[1], roof_centre[2] + res / 2)

    def parked_car_colour():
        page.js("window.cndtViewer.setColoring('label')")
        page.look_down_at(roof_top)
        page.js(f"window.cndtViewer.setHeightClip(-1000, {clip_top})")
        rgb, at = page.pixel(roof_top)
        expect(close_rgb(rgb, CAR_RGB), f"pixel {at} over the parked car is {rgb}, not the car colour {CAR_RGB}")
        page.js("window.cndtViewer.setColoring('height')")
        rgb, at = page.pixel(roof_top)
        expect(not close_rgb(rgb, CAR_RGB, 20), f"coloured by height the car pixel {at} is still {rgb}")
        page.js("window.cndtViewer.setColoring('label')")

    def click_shows_payload():
        page.look_down_at(roof_top)
        # Only the roof's layer of cells: the click can hit no other cell.
        page.js(f"window.cndtViewer.setHeightClip({roof_centre[2] - 0.05}, {roof_centre[2] + 0.05})")
        page.render()
        x, y = page.project(roof_top)
        browser.click(x, y)
        browser.wait_for("!document.getElementById('inspector').hidden", 10)
        rows = page.inspector()
        expect(f"({roof_key[0]}, {roof_key[1]}, {roof_key[2]}), depth 16" in rows.get("key", ""),
               f"key {rows.get('key')} is not {roof_key}")
        expect("({:.3f}, {:.3f}, {:.3f})".format(*roof_centre) in rows.get("centre", ""),
               f"centre {rows.get('centre')} is not {roof_centre}")
        expect(rows.get("occupancy", "").startswith(f"{roof['occupancy']:.4f}"),
               f"occupancy {rows.get('occupancy')} is not {roof['occupancy']:.4f}")
        instance = roof["label"] >> 16
        expect(rows.get("label", "").startswith(f"car ({CAR_CLASS}), instance {instance}"),
               f"label {rows.get('label')} is not car instance {instance}")
        expect(f"car #{instance}:" in rows.get("histogram", ""), f"histogram {rows.get('histogram')} has no car #{instance}")
        cluster = rows.get("cluster", "")
        expect(cluster.startswith(f"{roof['cluster']}:") if roof["cluster"] else cluster == "none",
               f"cluster {cluster} is not {roof['cluster']}")
        mean = [float(v) for v in re.findall(r"-?\d+\.\d+", rows.get("mean", ""))]
        expect(len(mean) == 3 and all(abs(m - roof[a]) < 0.0015 for m, a in zip(mean, "xyz")),
               f"mean {rows.get('mean')} is not ({roof['x']:.3f}, {roof['y']:.3f}, {roof['z']:.3f})")
        expect(float(rows.get("points", "0")) > 0, f"points N {rows.get('points')}")
        for field in ("covariance", "membership", "hits", "passes", "gaussian"):
            expect(field in rows, f"the payload has no {field} row: {rows}")
        expect(len(re.findall(r"e[-+]\d+", rows["covariance"])) == 9, f"covariance {rows['covariance']} is not 3 x 3")

    def gaussians():
        page.js("window.cndtViewer.setHeightClip(-1000, 1000)")
        page.look_down_at(roof_top, 15)
        page.js("window.cndtViewer.setGaussians(true)")
        page.render()
        n = page.js("window.cndtViewer.counts().ellipsoids")
        expect(n > 0, "no Gaussian drawn near the car")
        page.js("window.cndtViewer.setGaussians(false)")

    checks.run("page loads", lambda: None)
    checks.run("canvas is not blank", not_blank)
    checks.run("camera starts framed on the map, not edge-on", framed)
    checks.run("pixel over a parked car has the car colour", parked_car_colour)
    checks.run("click on a car cell shows its payload", click_shows_payload)
    checks.run("Gaussians drawn on demand", gaussians)
    errors = [line for line in browser.console() if line.startswith(("error", "exception"))]
    checks.run("no errors in the console", lambda: expect(not errors, "\n".join(errors)))
    return checks.failed


def check_diff(work, browser, screenshot):
    checks = Checks()
    text = open(f"{work}/diff.txt").read()
    browser.events.clear()
    page = Page(browser, f"{work}/diff.html")
    res = page.res
    before = {key_of(c, res): c for c in read_ply(f"{work}/a.ply")}
    after = {key_of(c, res): c for c in read_ply(f"{work}/b.ply")}
    removed = [k for k in before if k not in after]

    def counts_match_cli():
        cli_removed, cli_added = cli_count(text, "removed"), cli_count(text, "added")
        counts = page.js("window.cndtViewer.counts()")
        shown = page.js("document.querySelector('[data-field=removed-count]').textContent")
        expect(counts["removed"] == cli_removed, f"the page counts {counts['removed']} removed cells, the CLI {cli_removed}")
        expect(int(shown.replace(",", "")) == cli_removed, f"the page shows {shown} removed cells, the CLI {cli_removed}")
        expect(counts["added"] == cli_added, f"the page counts {counts['added']} added cells, the CLI {cli_added}")
        # And both agree with the cells themselves (occupied leaves, all of depth 16 here).
        expect(len(removed) == cli_removed, f"{len(removed)} cells of a.ply are not in b.ply, the CLI says {cli_removed}")
        expect(cli_removed > 0, "the update removed nothing: the test scene has no departed car")

    def objects_listed():
        cli_objects = re.findall(r"^  (\S.*?): (\d+) of (\d+)$", text, re.M)
        expect(cli_objects, f"the CLI lists no removed object:\n{text}")
        items = page.js("[...document.querySelectorAll('#removed-objects li')].map(e => e.textContent)")
        for name, n, total in cli_objects:
            if name.startswith("..."):
                continue
            page_name = re.sub(r" \(cluster (\d+)\)", r", cluster \1", name)
            expect(f"{page_name}: {n} of {total} cells" in items, f"the page does not list '{name}: {n} of {total}': {items[:5]}")
        departed = {int(o["instance"]) for o in read_csv(f"{work}/sim/sequences/01/objects.csv") if o["status"] == "left"}
        listed = {int(i) for i in re.findall(r"^car (\d+):", "\n".join(items), re.M)}
        expect(departed & listed, f"none of the departed cars {sorted(departed)} is listed: {items[:8]}")

    # A removed cell that is the top of its column in a.ot, on a departed car if there is one.
    departed = {int(o["instance"]) for o in read_csv(f"{work}/sim/sequences/01/objects.csv") if o["status"] == "left"}
    on_car = [k for k in removed if before[k]["label"] >> 16 in departed] or removed
    target = max(on_car, key=lambda k: k[2]) if on_car else None

    def removed_cell_is_red():
        expect(target, "no removed cell")
        centre = centre_of(target, res)
        page.look_down_at((centre[0], centre[1], centre[2] + res / 2))
        page.js(f"window.cndtViewer.setHeightClip({centre[2] - 0.05}, {centre[2] + 0.05})")
        rgb, at = page.pixel((centre[0], centre[1], centre[2] + res / 2))
        expect(close_rgb(rgb, REMOVED_RGB), f"pixel {at} over removed cell {target} is {rgb}, not {REMOVED_RGB}")
        x, y = page.project((centre[0], centre[1], centre[2] + res / 2))
        browser.click(x, y)
        browser.wait_for("!document.getElementById('inspector').hidden", 10)
        rows = page.inspector()
        expect("removed by the update" in rows.get("change", ""), f"the inspector says {rows.get('change')}")
        expect(f"({target[0]}, {target[1]}, {target[2]})" in rows.get("key", ""), f"clicked {rows.get('key')}, not {target}")

    def views_switch():
        page.js("window.cndtViewer.setHeightClip(-1000, 1000)")
        page.js("window.cndtViewer.setView(window.cndtViewer.view())")
        drawn = {}
        for view in ("first", "second", "changes"):
            page.js(f"window.cndtViewer.setDiffView('{view}')")
            drawn[view] = page.js("window.cndtViewer.render().boxes")
        expect(all(drawn.values()), f"a view draws nothing: {drawn}")

    checks.run("page loads", lambda: None)
    checks.run("removed and added counts are the CLI's", counts_match_cli)
    checks.run("objects that lost cells are listed", objects_listed)
    checks.run("a removed cell is drawn red and says so on a click", removed_cell_is_red)
    checks.run("first map, second map and changes views", views_switch)
    if screenshot:
        def take():
            objects = page.header["diff"]["objects"]
            centre = objects[0]["centre"] if objects else None
            page.js("window.cndtViewer.setDiffView('changes')")
            page.js("window.cndtViewer.setHeightClip(-1000, 1000)")
            if centre:
                page.js(f"window.cndtViewer.setView({{target: [{centre[0]}, {centre[1]}, {centre[2]}], distance: 55, "
                        f"azimuth: -115, elevation: 42}})")
                page.js("window.cndtViewer.pan(-150, 110)")  # the object below left of the inspector
            page.render()
            with open(screenshot, "wb") as f:
                f.write(browser.screenshot())
        checks.run(f"screenshot {screenshot}", take)
    errors = [line for line in browser.console() if line.startswith(("error", "exception"))]
    checks.run("no errors in the console", lambda: expect(not errors, "\n".join(errors)))
    return checks.failed


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("what", choices=["make-maps", "pages", "single", "diff"])
    parser.add_argument("--work", required=True)
    parser.add_argument("--cndt")
    parser.add_argument("--scans", type=int, default=6)
    parser.add_argument("--screenshot")
    args = parser.parse_args()
    if args.what == "make-maps":
        make_maps(args.cndt, args.work, args.scans)
        return 0
    if not find_chromium():
        print("no Chromium (Debian: apt-get install chromium): skipped")
        return SKIP
    failed = 0
    try:
        with Chromium(width=WIDTH, height=HEIGHT) as browser:
            if args.what in ("single", "pages"):
                print("== the one-map page (a.ot)")
                failed += check_single(args.work, browser)
            if args.what in ("diff", "pages"):
                print("== the two-map page (a.ot -> b.ot)")
                failed += check_diff(args.work, browser, args.screenshot)
    except BrowserError as e:
        print(f"[ FAIL ] the browser: {e}")
        return 1
    except AssertionError as e:  # a page that does not load
        print(f"[ FAIL ] {e}")
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
