"""gazeview's page in headless chromium against a running gazed and gazeview: frames arrive
and advance, a click on the left eye sends a look and the gaze moves, the poke button
pokes what the robot fixates and its mask arrives, a bad request shows its error, and the bridge refuses what is not a call. Screenshots go to --out.
Exit 0 when every check held; else 1, with the check that failed."""
import argparse
import json
import os
import struct
import sys
import time

import websocket

from cdp import CdpError, Chromium


def check(condition, message):
    if not condition:
        raise CdpError(message)
    print("ok:", message, flush=True)


def frames_arrive_and_advance(page):
    page.wait_for("typeof gazeview === 'object' && gazeview.connected", 20, "the page's WebSocket to gazeview opens")
    page.wait_for("(gazeview.frames.left_eye || {}).count > 10 && (gazeview.frames.right_eye || {}).count > 10", 30,
                  "ten frames of each eye arrive")
    first = page.evaluate("gazeview.frames.left_eye.header.sequence")
    time.sleep(2)
    last = page.evaluate("gazeview.frames.left_eye.header.sequence")
    stats = page.evaluate("gazeview.stats")
    check(last > first, f"the left eye advances: frame {first} -> {last} in 2 s, page {stats['fps']:.1f} fps, "
                        f"{stats['latencyMs']:.0f} ms from {stats['latencyFrom']}")
    check(page.evaluate("gazeview.status !== null && document.getElementById('status').textContent.startsWith('gazed ')"),
          "the status line shows gazed: " + page.evaluate("document.getElementById('status').textContent"))


def a_page_that_falls_behind_is_sent_the_newest_frame(url):
    """A client of /live that takes one frame in flight and does not acknowledge it is sent
    no more of that channel; its acknowledgement brings the newest frame, not the next."""
    live = websocket.create_connection(url.replace("http://", "ws://") + "live", timeout=5)
    try:
        live.send(json.dumps({"channels": ["left_eye"], "frames_in_flight": 1}))
        # Frames sent before the bridge read that, then the one in flight.
        before = left_eye_frames(live, 1)
        held = left_eye_frames(live, 2)
        check(before and not held, f"unacknowledged, the left eye sends {len(before)} frame(s) and then none in 2 s "
                                   f"(got {len(held)}: {held[:5]})")
        live.send(json.dumps({"ack": "left_eye"}))
        newest = left_eye_frames(live, 5, first_only=True)
        check(newest and newest[0] > before[-1] + 5, f"the acknowledgement brings the newest frame: {before[-1]} -> {newest}")
    finally:
        live.close()


def left_eye_frames(live, seconds, first_only=False):
    """The sequence numbers of the left-eye frames `live` receives within `seconds`."""
    sequences = []
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline and not (first_only and sequences):
        live.settimeout(max(deadline - time.monotonic(), 0.01))
        try:
            message = live.recv()
        except websocket.WebSocketTimeoutException:
            break
        header = frame_header(message) if isinstance(message, bytes) else {}
        if header.get("channel") == "left_eye":
            sequences.append(header["sequence"])
    return sequences


def frame_header(message):
    (length,) = struct.unpack(">I", message[:4])
    return json.loads(message[4:4 + length])


def a_click_looks_there(page):
    page.wait_for("gazeview.gaze !== null", 10, "the gaze state arrives over DDS")
    # Straight ahead first: wherever attention took the gaze, a click left of centre has room to turn it.
    ahead = post(page, "LookAt", json.dumps({"direction": {"azimuth_deg": 0, "elevation_deg": 0}}))
    check(ahead == [200, True, ""], f"LookAt straight ahead: {ahead}")
    page.wait_for("Math.abs(gazeview.gaze.azimuth_deg) < 5 && gazeview.gaze.mode === 'fixate'", 15,
                  "the gaze reaches straight ahead")
    # The person across the table is in view: flat-track's outline and the mesh it follows arrive.
    mesh = page.wait_for("gazeview.headPose && gazeview.headPose.tracked && gazeview.headPose.points.length", 15,
                         "flat-track follows the person's head with a mesh")
    check(mesh > 0, f"the head pose carries flat-track's mesh: {mesh} nodes")
    before = page.evaluate("gazeview.gaze.azimuth_deg")
    # A click a fifth of the way in from the left edge of the left eye: the gaze turns left (azimuth grows).
    frame = page.evaluate("gazeview.frames.left_eye.header")
    click_left_eye(page, frame["width"] * 0.2, frame["height"] * 0.5)
    page.wait_for("gazeview.lastAnswer.startsWith('looking at pixel')", 15, "the click's LookAt is answered")
    page.wait_for(f"Math.abs(gazeview.gaze.azimuth_deg - ({before})) > 3", 15, "the gaze moves by more than 3 deg")
    after = page.evaluate("gazeview.gaze.azimuth_deg")
    check(after > before, f"the click turned the gaze left: azimuth {before:.1f} -> {after:.1f} deg "
                          f"({page.evaluate('gazeview.lastAnswer')})")
    page.wait_for("gazeview.events.some((e) => e.kind.startsWith('gaze.'))", 10, "a gaze event reaches the log")
    check(True, "the event log has the look's gaze events")


def post(page, method, body):
    """The page's own POST to gazeview's /api/call: [HTTP status, ok, error code or ""]."""
    return page.evaluate(f"fetch('/api/call/{method}', {{method: 'POST', body: {json.dumps(body)}}})"
                         ".then(async (r) => { const j = await r.json(); return [r.status, j.ok, j.ok ? '' : j.error.code]; })")


def click_left_eye(page, u, v):
    """Clicks the left eye at image pixel (u, v)."""
    frame = page.evaluate("gazeview.frames.left_eye.header")
    box = page.evaluate("(() => { const r = document.getElementById('left_eye').getBoundingClientRect();"
                        " return [r.left, r.top, r.width, r.height]; })()")
    x, y = box[0] + box[2] * u / frame["width"], box[1] + box[3] * v / frame["height"]
    hit = page.evaluate(f"(document.elementFromPoint({x}, {y}) || {{}}).id")
    check(hit == "left_eye", f"the click at ({x:.0f}, {y:.0f}) is on the left eye (the page has {hit!r} there)")
    page.click(x, y)


def the_poke_button_pokes_what_it_fixates(page):
    # Down at the table, then a click on the car: what a user does before pressing Poke.
    looked = post(page, "LookAt", json.dumps({"direction": {"azimuth_deg": -12, "elevation_deg": -45}}))
    check(looked == [200, True, ""], f"LookAt down at the table: {looked}")
    page.wait_for("gazeview.gaze.elevation_deg < -35 && gazeview.gaze.mode === 'fixate'", 15, "the gaze reaches the table")
    page.evaluate("gazeview.lastAnswer = ''")
    click_left_eye(page, 152, 175)
    page.wait_for("gazeview.lastAnswer.startsWith('looking at pixel')", 15, "the click on the car is answered")
    page.wait_for("gazeview.gaze.mode === 'fixate' && gazeview.gaze.eyes_done", 15, "the gaze fixates the car")
    page.evaluate("document.getElementById('poke').click()")
    progress = page.wait_for("(t => /DONE|FAILED|CANCELLED/.test(t) && t)"
                             "(document.getElementById('poke_progress').textContent)", 120, "the poke ends")
    check("DONE" in progress, f"the poke's progress ends DONE: {progress}")
    page.wait_for("gazeview.frames.mask && gazeview.frames.contact && gazeview.segmentation", 10,
                  "the mask, its contact frame and the record arrive")
    line = page.evaluate("document.getElementById('segmentation_line').textContent")
    check(page.evaluate("gazeview.segmentation.stage") == "done", f"the last poke panel shows it: {line}")


def a_bad_request_shows_its_error(page):
    page.evaluate("document.getElementById('find_word').value = 'boat'")
    page.evaluate("document.getElementById('find').click()")
    text = page.wait_for("!document.getElementById('error').hidden && document.getElementById('error').textContent",
                         20, "the error of finding a word never given appears")
    check(text.startswith("NOT_FOUND (NEVER_NAMED, field word)"), f"the page shows gazed's refusal: {text}")
    unknown = post(page, "NoSuchMethod", "{}")
    check(unknown == [404, False, "NOT_FOUND"], f"an unknown method is refused by the bridge: {unknown}")
    bad = post(page, "LookAt", '{"pixel": 3')
    check(bad == [400, False, "INVALID_ARGUMENT"], f"a request that is not JSON is refused: {bad}")
    huge = page.evaluate("fetch('/api/call/LookAt', {method: 'POST', body: 'x'.repeat(2 << 20)})"
                         ".then(async (r) => [r.status, (await r.json()).error.code])")
    check(huge == [413, "INVALID_ARGUMENT"], f"a request of 2 MiB is refused: {huge}")
    nan = post(page, "LookAt", '{"pixel": {"u": "NaN", "v": 1}}')
    check(nan == [200, False, "INVALID_ARGUMENT"], f"a NaN pixel reaches gazed and is refused: {nan}")


def page_state(page):
    """What the page last answered and showed, for a failure's message."""
    try:
        return page.evaluate("JSON.stringify({lastAnswer: gazeview.lastAnswer, lastError: gazeview.lastError,"
                             " connected: gazeview.connected, gaze: gazeview.gaze})")
    except CdpError as error:
        return f"unreadable ({error})"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--url", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    with Chromium() as page:
        try:
            page.navigate(args.url)
            frames_arrive_and_advance(page)
            a_page_that_falls_behind_is_sent_the_newest_frame(args.url)
            page.evaluate("document.getElementById('show_attention').click()")
            time.sleep(0.5)
            page.screenshot(os.path.join(args.out, "viewer_attention.png"))
            page.evaluate("document.getElementById('show_attention').click()")
            a_click_looks_there(page)
            time.sleep(1)
            page.screenshot(os.path.join(args.out, "viewer_look.png"))
            the_poke_button_pokes_what_it_fixates(page)
            time.sleep(1)
            page.screenshot(os.path.join(args.out, "viewer_poke.png"))
            a_bad_request_shows_its_error(page)
            page.screenshot(os.path.join(args.out, "viewer_error.png"))
        except CdpError as error:
            page.screenshot(os.path.join(args.out, "viewer_failed.png"))
            print(f"FAILED: {error}\npage console: {page.console[-10:]}\npage: {page_state(page)}", flush=True)
            return 1
    print(f"screenshots in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
