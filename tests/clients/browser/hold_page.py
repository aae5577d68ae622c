"""Holds gazeview's page open in headless chromium for --seconds, streaming, and reports
what the page itself measures: the left eye's frames drawn per second and the delay from
the frame's stamp (or, for sim-stamped frames, from the bridge) to the page. For
tests/bench/viewer_cost_bench; prints one line "page: ..." at the end."""
import argparse
import statistics
import sys
import time

from cdp import CdpError, Chromium


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--url", required=True)
    parser.add_argument("--seconds", type=float, default=15)
    args = parser.parse_args()
    with Chromium() as page:
        try:
            page.open_viewer(args.url)
            print("page: open", flush=True)
            drawn0, t0 = page.evaluate("gazeview.stats.drawn"), time.monotonic()
            latencies, source = [], ""
            while time.monotonic() - t0 < args.seconds:
                time.sleep(0.25)
                stats = page.evaluate("gazeview.stats")
                latencies.append(stats["latencyMs"])
                source = stats["latencyFrom"]
            drawn = page.evaluate("gazeview.stats.drawn") - drawn0
            elapsed = time.monotonic() - t0
            size = page.evaluate("[gazeview.frames.left_eye.header.width, gazeview.frames.left_eye.header.height]")
        except CdpError as error:
            print(f"page: FAILED: {error}", flush=True)
            return 1
    latencies.sort()
    print(f"page: {size[0]}x{size[1]}, {drawn / elapsed:.1f} frames drawn/s, latency from {source} median "
          f"{statistics.median(latencies):.0f} ms, p90 {latencies[int(0.9 * (len(latencies) - 1))]:.0f} ms", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
