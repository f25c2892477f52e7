#!/usr/bin/python3
"""The calibration page (samples/web) in a real browser: headless Chromium driven by chromedriver
through Selenium (Debian's chromium, chromium-driver, python3-selenium).

    test_page.py URL PHOTO_DIR --expect METHOD=RMS ... [--tol 1e-3] [--screenshot PNG] [--bad-photo JPG]

URL serves the page with opencv.js beside it; PHOTO_DIR holds OpenCV's left*.jpg (9x6 board). Each
--expect is the main job's RMS for the page's method of that name (cv.cornerSubPix,
cv.cornerSubPixModel). Checks, each a failure when it does not hold:
  1. the page loads opencv.js in its worker (state ready);
  2. bad inputs give their messages: a file that is not an image, a photo without the board, too few
     views; a board size no photo shows;
  3. the 13 photos calibrate (state done) with each method's RMS within --tol of the main job's,
     the main thread answering timers all along (the longest gap between 50 ms ticks) and progress
     shown; the YAML download parses as OpenCV's FileStorage (cv2, when this Python has it) with
     the best method's camera matrix.
Prints one line per check and a summary; exit 1 on a failure."""
import argparse
import glob
import json
import os
import sys
import tempfile
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By

failures = []


def check(ok, what):
    print(('ok     ' if ok else 'FAILED ') + what, flush=True)
    if not ok:
        failures.append(what)
    return ok


def state(d):
    return d.execute_script('return document.body.dataset.state')


def wait_state(d, states, timeout, poll=None):
    t0 = time.time()
    while time.time() - t0 < timeout:
        s = state(d)
        if s in states:
            return s
        if poll:
            poll()
        time.sleep(0.1)
    return state(d)


def messages(d):
    return [(li.get_attribute('class'), li.text) for li in d.find_elements(By.CSS_SELECTOR, '#messages li')]


def run(d, paths, board, timeout):
    """choose the files, set the board, press Calibrate; the final state, the messages, what was seen meanwhile"""
    d.execute_script("""
        window.__ticks = []; clearInterval(window.__tick);
        window.__tick = setInterval(() => window.__ticks.push(performance.now()), 50);""")
    d.execute_script("document.getElementById('files').value = ''")
    d.find_element(By.ID, 'files').send_keys('\n'.join(paths))
    for i, v in (('bw', board[0]), ('bh', board[1])):
        e = d.find_element(By.ID, i)
        e.clear()
        e.send_keys(str(v))
    d.find_element(By.ID, 'go').click()
    seen = set()
    s = wait_state(d, ('done', 'failed'), timeout, poll=lambda: seen.add(d.find_element(By.ID, 'status').text))
    ticks = d.execute_script('clearInterval(window.__tick); return window.__ticks')
    gap = max((b - a for a, b in zip(ticks, ticks[1:])), default=float('inf'))
    return s, messages(d), seen, gap


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('url')
    ap.add_argument('photos')
    ap.add_argument('--expect', action='append', default=[], help='METHOD=RMS of the main job')
    ap.add_argument('--tol', type=float, default=1e-3)
    ap.add_argument('--bad-photo', help='a photo without the board')
    ap.add_argument('--screenshot')
    ap.add_argument('--timeout', type=float, default=600)
    a = ap.parse_args()
    photos = sorted(glob.glob(os.path.join(a.photos, 'left[0-9]*.jpg')))
    if not check(len(photos) == 13, '%d of OpenCV\'s left*.jpg in %s' % (len(photos), a.photos)):
        return 1
    expect = dict(e.split('=', 1) for e in a.expect)

    opts = webdriver.ChromeOptions()
    opts.binary_location = '/usr/bin/chromium'
    for o in ('--headless=new', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--window-size=1200,2000'):
        opts.add_argument(o)
    d = webdriver.Chrome(service=Service('/usr/bin/chromedriver'), options=opts)
    try:
        print('browser: %s %s' % (d.capabilities.get('browserName'), d.capabilities.get('browserVersion')), flush=True)
        t0 = time.time()
        d.get(a.url)
        check(wait_state(d, ('ready', 'failed'), 120) == 'ready', 'opencv.js loaded in the worker (%.1f s)' % (time.time() - t0))

        # 2. bad inputs
        tmp = tempfile.mkdtemp()
        txt = os.path.join(tmp, 'notes.txt')
        with open(txt, 'w') as f:
            f.write('not an image\n')
        bad = [txt] + ([a.bad_photo] if a.bad_photo else []) + photos[:2]
        s, msgs, _, _ = run(d, bad, (9, 6), 120)
        text = ' | '.join(m for _, m in msgs)
        print('       messages: ' + text)
        check(s == 'failed', 'too few views: the run fails (state %s)' % s)
        check(any(c == 'warning' and 'notes.txt is not an image' in m for c, m in msgs), 'a text file: "is not an image"')
        if a.bad_photo:
            name = os.path.basename(a.bad_photo)
            check(any(c == 'warning' and ('no 9x6 board found in ' + name) in m for c, m in msgs),
                  'a photo without the board: "no 9x6 board found in %s"' % name)
        check(any(c == 'error' and 'at least 3 are needed' in m for c, m in msgs), 'too few views: "at least 3 are needed"')
        s, msgs, _, _ = run(d, photos[:3], (8, 8), 300)
        print('       messages: ' + ' | '.join(m for _, m in msgs))
        check(s == 'failed' and any(c == 'error' and "is that the board's size" in m for c, m in msgs),
              'a board size no photo shows (8x8): "is that the board\'s size"')

        # 3. the calibration
        t0 = time.time()
        s, msgs, seen, gap = run(d, photos, (9, 6), a.timeout)
        dt = time.time() - t0
        check(s == 'done', 'calibration of %d photos: state %s in %.1f s' % (len(photos), s, dt))
        if s != 'done':
            print('       messages: ' + ' | '.join(m for _, m in msgs))
            return 1
        check(not msgs, 'no warnings (%d)' % len(msgs))
        check(any('view' in t for t in seen), 'progress shown (%d distinct status lines)' % len(seen))
        check(gap < 250, 'the page stays responsive: longest gap between 50 ms timer ticks %.0f ms' % gap)
        res = d.execute_script('return window.subpixResult')
        for m in res['methods']:
            print('       %-22s RMS %.6f px  fx %.2f fy %.2f cx %.2f cy %.2f  removed %s  rounds %d  refine %.0f ms' % (
                m['name'], m['rms'], m['K'][0], m['K'][4], m['K'][2], m['K'][5], m['removed'], m['rounds'], m['ms']))
        for name, rms in expect.items():
            m = next((m for m in res['methods'] if m['name'] == name), None)
            if check(m is not None, 'method %s in the page' % name):
                check(abs(m['rms'] - float(rms)) <= a.tol,
                      '%s: page %.6f px, main job %s px (|diff| %.1e <= %g)' % (name, m['rms'], rms, abs(m['rms'] - float(rms)), a.tol))
        best = min((m for m in res['methods'] if m['kind'] != 'none'), key=lambda m: m['rms'])
        js = json.loads(res['json'])
        check(js['method'] == best['name'] and abs(js['camera_matrix'][0][0] - best['K'][0]) < 1e-9,
              'JSON download: %s, fx %.4f' % (js['method'], js['camera_matrix'][0][0]))
        try:
            import cv2
        except ImportError:
            cv2 = None
        if cv2 is not None:
            path = os.path.join(tmp, 'calibration.yml')
            with open(path, 'w') as f:
                f.write(res['yaml'])
            fs = cv2.FileStorage(path, cv2.FILE_STORAGE_READ)
            K = fs.getNode('camera_matrix').mat()
            check(K is not None and K.shape == (3, 3) and abs(K[0, 0] - best['K'][0]) < 1e-9 and
                  fs.getNode('method').string() == best['name'] and fs.getNode('image_width').real() == 640,
                  'YAML download read by cv2.FileStorage %s: fx %.4f' % (cv2.__version__, K[0, 0] if K is not None else float('nan')))
        if a.screenshot:
            for _ in range(2):  # (the page reflows at the new size)
                h = d.execute_script('return document.documentElement.scrollHeight')
                w = d.execute_script('return document.documentElement.scrollWidth')
                d.set_window_size(max(1200, w + 40), h + 160)
            d.save_screenshot(a.screenshot)
            print('       screenshot: ' + a.screenshot)
    finally:
        d.quit()
    print('web: %d failed' % len(failures))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
