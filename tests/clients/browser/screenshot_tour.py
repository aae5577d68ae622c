"""The README's two screenshots of gazeview (clients/doc/), taken as a user would take
them: against a running gazed (the default run) and gazeview, the page looks down at the
table, clicks the car, pokes it, selects it by its box, names it 'car' three times, looks
at the person and finds the car by name.
  python3 tests/clients/browser/screenshot_tour.py [--url http://127.0.0.1:8080/] [--out clients/doc]"""
import argparse
import os
import sys
import time

from cdp import Chromium


def click_left_eye(page, u, v):
    frame = page.evaluate("gazeview.frames.left_eye.header")
    box = page.evaluate("(() => { const r = document.getElementById('left_eye').getBoundingClientRect();"
                        " return [r.left, r.top, r.width, r.height]; })()")
    page.click(box[0] + box[2] * u / frame["width"], box[1] + box[3] * v / frame["height"])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--url", default="http://127.0.0.1:8080/")
    parser.add_argument("--out", default="clients/doc")
    args = parser.parse_args()
    with Chromium(width=1600, height=760) as page:
        page.navigate(args.url)
        page.wait_for("typeof gazeview === 'object' && gazeview.connected && gazeview.gaze", 20, "the page is live")
        time.sleep(8)  # it looks around on its own; the egomap fills
        page.evaluate("fetch('/api/call/LookAt', {method: 'POST', body: JSON.stringify("
                      "{direction: {azimuth_deg: -12, elevation_deg: -45}})})")
        time.sleep(2)
        click_left_eye(page, 152, 175)  # the car, seen from there
        time.sleep(2)
        page.evaluate("document.getElementById('poke').click()")
        page.wait_for("/DONE|FAILED/.test(document.getElementById('poke_progress').textContent)", 60, "the poke ends")
        time.sleep(3)
        page.screenshot(os.path.join(args.out, "gazeview_poke.png"))
        centre = page.wait_for("(gazeview.recognition.sightings.find((s) => s.object === 'objects/0') || {}).centre",
                               20, "recognition sees the poked car")
        click_left_eye(page, centre[0], centre[1])
        time.sleep(2.5)
        for _ in range(3):
            page.evaluate("document.getElementById('name_word').value = 'car'; document.getElementById('name').click()")
            time.sleep(1.5)
        page.evaluate("document.getElementById('look_person').click()")
        time.sleep(5)
        page.evaluate("document.getElementById('find_word').value = 'car'; document.getElementById('find').click()")
        page.wait_for("gazeview.lastAnswer.startsWith('found') || gazeview.lastError", 60, "the find ends")
        time.sleep(1.5)
        page.screenshot(os.path.join(args.out, "gazeview_find.png"))
        print(page.evaluate("gazeview.lastAnswer") or page.evaluate("gazeview.lastError"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
