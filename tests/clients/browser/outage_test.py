"""gazeview's page through outages, as someone leaving it open meets them: gazed killed and
started again, then gazeview stopped and started again. The page must say which one is
gone and come back by itself, frames advancing, with no reload. The driver (the gtest)
takes gazed or gazeview away when this prints "step: ... may go" and starts it again on
"step: ... may return". Exit 0 when every check held; else 1, with the check that failed."""
import argparse
import sys

from cdp import CdpError, Chromium


def check(condition, message):
    if not condition:
        raise CdpError(message)
    print("ok:", message, flush=True)


def step(what):
    print("step:", what, flush=True)


GAZED_SHOWN = ("(t => t.startsWith('gazed ') && !t.startsWith('gazed is not'))"
               "(document.getElementById('status').textContent)")


def status(page):
    return page.evaluate("document.getElementById('status').textContent")


def frames_advance(page, what, timeout_s):
    first = page.evaluate("(gazeview.frames.left_eye || {header: {sequence: -1}}).header.sequence")
    page.wait_for(f"gazeview.connected && (gazeview.frames.left_eye || {{header: {{}}}}).header.sequence !== {first}",
                  timeout_s, what)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--url", required=True)
    args = parser.parse_args()
    with Chromium() as page:
        try:
            page.open_viewer(args.url)
            page.wait_for(GAZED_SHOWN, 10, "the status line shows gazed")

            step("gazed may go")
            page.wait_for("document.getElementById('status').textContent.startsWith('gazed is not reachable')", 20,
                          "the status line says gazed is gone")
            check(page.evaluate("document.getElementById('status').className") == "down",
                  f"with gazed killed the page says so: {status(page)}")
            step("gazed may return")
            page.wait_for(GAZED_SHOWN, 40,
                          "the status line shows gazed again")
            frames_advance(page, "the eyes' frames come again from the restarted gazed", 20)
            check(True, f"gazed restarted, the page carries on by itself: {status(page)}")

            shown = status(page)
            step("gazeview may go")
            page.wait_for("!gazeview.connected", 20, "the page sees gazeview go")
            page.wait_for("document.getElementById('status').textContent.startsWith('gazeview is not reachable')", 5,
                          "the status line says gazeview is gone")
            check(True, f"with gazeview stopped the page says so: {status(page)}")
            step("gazeview may return")
            frames_advance(page, "the page reconnects to the restarted gazeview and frames come again", 30)
            page.wait_for(f"{GAZED_SHOWN} && document.getElementById('status').textContent !== {shown!r}", 10,
                          "the status line shows gazed afresh through the new gazeview")
            check(True, f"gazeview restarted, the page reconnected by itself: {status(page)}")
        except CdpError as error:
            print(f"FAILED: {error}\npage console: {page.console[-10:]}", flush=True)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
