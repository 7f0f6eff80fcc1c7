#!/usr/bin/python3
"""Browser test of `refinery run --html` (docs/viewer.md).

Writes the replay of one run config, checks the page's data without a browser, then loads
it in headless Chromium (WebGL through SwiftShader), drives the timeline through the page's
own controls, takes screenshots and checks them: the robot's pixels move between two times,
the goal object is drawn on its goal region at the end (and not at the start), the page
logs no console error and requests nothing from the network. Then it breaks the replay on
purpose (the robot and the objects frozen at their start) and requires the same checks to
fail on it, so that they are known to be able to fail.

Exit 0: passed; 1: failed; 77: Chromium, chromedriver or Selenium missing (ctest skips).
Run by ctest (tests/replay/CMakeLists.txt) with Debian's /usr/bin/python3, which sees
Debian's python3-selenium and python3-pil.
"""
import argparse
import base64
import io
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

SKIP = 77
MAX_PAGE_BYTES = 10 * 1000 * 1000


class CheckFailed(Exception):
    pass


def check(condition, message):
    if not condition:
        raise CheckFailed(message)


# ---- The page's data, without a browser ------------------------------------------------

DATA_RE = re.compile(r'(<script type="application/json" id="replay-data">)(.*?)(</script>)', re.S)


def page_data(html):
    match = DATA_RE.search(html)
    check(match is not None, "the page has no replay-data element")
    return json.loads(match.group(2))


def with_data(html, data):
    text = json.dumps(data).replace("</", "<\\/")
    return DATA_RE.sub(lambda m: m.group(1) + text + m.group(3), html, count=1)


def check_data(html, data):
    check(len(html.encode()) < MAX_PAGE_BYTES, f"the page has {len(html.encode())} bytes")
    check(re.search(r"<(script|link|img|iframe)[^>]*\s(src|href)=", html) is None,
          "the page refers to another file")
    check(data["solved"], f"the run is not solved: {data['status']}")
    check(data["frames"]["count"] > 10, "fewer than 10 frames")
    check(len(data["steps"]) >= 2, "fewer than 2 plan steps")
    check(data["robot"]["links"], "no robot link is drawn")


def frozen(data):
    """The replay with every frame equal to the first: the robot and the objects never move."""
    broken = json.loads(json.dumps(data))
    frames = broken["frames"]
    for key, per_frame in (("link_poses", len(data["robot"]["links"])),
                           ("object_poses", len(frames["objects"]))):
        raw = base64.b64decode(frames[key])
        first = raw[: per_frame * 7 * 4]
        frames[key] = base64.b64encode(first * frames["count"]).decode()
    return broken


# ---- The browser ------------------------------------------------------------------------

def browser(width, height):
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        return None, "Selenium is not installed (Debian: python3-selenium)"
    chromium = shutil.which("chromium")
    driver_path = shutil.which("chromedriver")
    if chromium is None or driver_path is None:
        return None, "Chromium or chromedriver is not installed (Debian: chromium, chromium-driver)"
    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu-sandbox",
                 "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                 "--ignore-gpu-blocklist", f"--window-size={width},{height}",
                 "--force-device-scale-factor=1", "--disable-extensions", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    return webdriver.Chrome(service=Service(driver_path), options=options), None


class Page:
    def __init__(self, driver, path):
        self.driver = driver
        driver.get("file://" + os.path.abspath(path))
        from selenium.webdriver.support.ui import WebDriverWait
        WebDriverWait(driver, 60).until(
            lambda d: d.execute_script("return document.body.dataset.ready") in ("1", "error"))
        error = driver.execute_script("return document.getElementById('error').textContent")
        check(driver.execute_script("return document.body.dataset.ready") == "1",
              f"the page did not start: {error}")

    def status(self):
        d = self.driver.execute_script("return Object.assign({}, document.body.dataset)")
        for key in ("objects", "onGoal", "screen"):
            d[key] = json.loads(d[key])
        d["time"] = float(d["time"])
        d["duration"] = float(d["duration"])
        d["step"] = int(d["step"])
        return d

    def seek(self, t):
        """Moves the timeline slider as a user drags it: its value, then its input event."""
        self.driver.execute_script(
            "const s = document.getElementById('timeline');"
            "s.value = String(arguments[0]); s.dispatchEvent(new Event('input'));", t)
        return self.status()

    def click(self, element_id):
        self.driver.find_element("id", element_id).click()
        return self.status()

    def screenshot(self):
        from PIL import Image
        return Image.open(io.BytesIO(self.driver.get_screenshot_as_png())).convert("RGB")

    def view_box(self):
        r = self.driver.execute_script(
            "const r = document.getElementById('view').getBoundingClientRect();"
            "return [r.left, r.top, r.right, r.bottom];")
        return tuple(int(v) for v in r)

    def console_errors(self):
        return [e["message"] for e in self.driver.get_log("browser") if e["level"] == "SEVERE"]

    def network_requests(self):
        urls = []
        for entry in self.driver.get_log("performance"):
            message = json.loads(entry["message"])["message"]
            if message.get("method") == "Network.requestWillBeSent":
                url = message["params"]["request"]["url"]
                if not url.startswith(("file://", "data:", "blob:")):
                    urls.append(url)
        return urls


def changed_pixels(a, b, box):
    from PIL import ImageChops
    diff = ImageChops.difference(a.crop(box), b.crop(box)).convert("L")
    return sum(1 for v in diff.getdata() if v > 40)


def amber_pixels_in(image, quad):
    """Pixels of the goal object's colour (amber, R.colors.target) inside a screen quad."""
    xs = [p[0] for p in quad]
    ys = [p[1] for p in quad]
    box = (max(int(min(xs)), 0), max(int(min(ys)), 0),
           min(int(max(xs)) + 1, image.width), min(int(max(ys)) + 1, image.height))
    if box[2] <= box[0] or box[3] <= box[1]:
        return 0
    count = 0
    for r, g, b in image.crop(box).getdata():
        if r > 150 and 70 < g < 0.85 * r and b < 0.45 * r:
            count += 1
    return count


def check_replay(page, data, shots=None):
    """The checks of one loaded page; raises CheckFailed at the first that fails."""
    steps = data["steps"]
    box = page.view_box()
    start = page.seek(0.0)
    image_start = page.screenshot()
    # Halfway through the first step's motion the arm (or base) is elsewhere.
    middle = page.seek(0.5 * (steps[0]["start"] + steps[0]["end"]))
    image_middle = page.screenshot()
    moved = changed_pixels(image_start, image_middle, box)
    check(moved > 300, f"the robot's pixels do not move between t=0 and t={middle['time']:.2f} "
                       f"({moved} pixels changed)")

    # Step through the plan with the page's own buttons.
    page.seek(0.0)
    status = page.click("next-step")
    check(status["step"] == 1 and abs(status["time"] - steps[1]["start"]) < 0.01,
          f"next step from t=0: step {status['step']} at {status['time']}")
    operator = page.driver.find_element("id", "operator").text
    check(steps[1]["action"] in operator, f"the operator shown is {operator!r}")
    status = page.click("prev-step")
    check(status["step"] == 0, f"previous step: step {status['step']}")

    end = page.seek(1e9)
    image_end = page.screenshot()
    check(abs(end["time"] - end["duration"]) < 1e-3, "the timeline does not reach the end")
    for name in data["goal"]["objects"]:
        region = end["onGoal"].get(name, "")
        check(region in data["goal"]["regions"], f"{name} is not on a goal region at the end")
        quad = end["screen"]["regions"][region]
        at_end = amber_pixels_in(image_end, quad)
        at_start = amber_pixels_in(image_start, start["screen"]["regions"][region])
        check(at_end > 40 and at_end > 4 * at_start,
              f"{name} is not drawn on {region} at the end ({at_end} pixels of its colour there, "
              f"{at_start} at the start)")
    errors = page.console_errors()
    check(not errors, f"console errors: {errors}")
    requests = page.network_requests()
    check(not requests, f"the page requested {requests}")
    if shots is not None:
        image_middle.save(shots + "-middle.png")
        image_end.save(shots + "-end.png")
        page.click("show-rejected")
        page.screenshot().save(shots + "-rejected.png")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", required=True, help="the refinery executable")
    parser.add_argument("--config", required=True, help="run config")
    parser.add_argument("--out", required=True, help="folder for the page and screenshots")
    parser.add_argument("--screenshots", help="save screenshots with this path prefix")
    parser.add_argument("--size", default="1100x760", help="browser window, WIDTHxHEIGHT")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    page_path = os.path.join(args.out, os.path.splitext(os.path.basename(args.config))[0] + ".html")
    run = subprocess.run([args.cli, "run", args.config, "--html", page_path],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if run.returncode != 0:
        print(run.stdout)
        print(f"FAIL: refinery run exited {run.returncode}")
        return 1
    with open(page_path, encoding="utf-8") as f:
        html = f.read()
    data = page_data(html)
    try:
        check_data(html, data)
    except CheckFailed as e:
        print(f"FAIL: {page_path}: {e}")
        return 1
    print(f"{page_path}: {len(html.encode())} bytes, {data['frames']['count']} frames, "
          f"{len(data['steps'])} steps, {len(data['samples']['rejected'])} rejected samples")

    width, height = (int(v) for v in args.size.split("x"))
    driver, why = browser(width, height)
    if driver is None:
        print(f"SKIP: {why}: the page's data was checked, the browser part is skipped")
        return SKIP
    try:
        try:
            check_replay(Page(driver, page_path), data, args.screenshots)
        except CheckFailed as e:
            print(f"FAIL: {page_path}: {e}")
            return 1
        print("the replay plays: robot moves, steps step, goal reached, no console error")
        broken_path = os.path.join(args.out, "frozen.html")
        with open(broken_path, "w", encoding="utf-8") as f:
            f.write(with_data(html, frozen(data)))
        try:
            check_replay(Page(driver, broken_path), data)
        except CheckFailed as e:
            print(f"the frozen replay is caught, as it must be: {e}")
            return 0
        print(f"FAIL: {broken_path}: a replay whose robot never moves passed the checks")
        return 1
    finally:
        driver.quit()


if __name__ == "__main__":
    sys.exit(main())
