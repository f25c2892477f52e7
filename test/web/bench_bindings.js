// Speed of the module in opencv.js against cv.cornerSubPix in the same run, under node:
//   node test/web/bench_bindings.js <opencv.js>
// One 9x6 board rendered exactly (cv.renderChessboard, 640x480), its 54 corners started 0.4 px off,
// winSize 9, eps 1e-4; the best of 5 calls of each, in microseconds per corner.
'use strict';
const cv0 = require(require('path').resolve(process.argv[2] || 'opencv.js'));
(async () => {
    const cv = await cv0;
    const K = cv.matFromArray(3, 3, cv.CV_64F, [600, 0, 320, 0, 600, 240, 0, 0, 1]);
    const r = cv.matFromArray(3, 1, cv.CV_64F, [0.25, -0.3, 0.05]), t = cv.matFromArray(3, 1, cv.CV_64F, [-4.5, -3, 14]);
    const img = new cv.Mat(), truth = new cv.Mat(), none = new cv.Mat(), gray = new cv.Mat();
    cv.renderChessboard(img, new cv.Rect(0, 0, 640, 480), K, none, r, t, new cv.Size(10, 7), 1.0, 40, 210, 1.2, 2, false);
    cv.projectChessboardCorners(truth, K, none, r, t, new cv.Size(10, 7), 1.0, false);
    img.convertTo(gray, cv.CV_8U);
    const start = Array.from(truth.data64F).map((x, i) => x + 0.4 * Math.sin(i));
    const n = start.length / 2, crit = {type: 3, maxCount: 100, epsilon: 1e-4};
    const us = {};
    for (const [name, f] of [['cv.cornerSubPix', cv.cornerSubPix], ['cv.cornerSubPixModel', cv.cornerSubPixModel]]) {
        let best = Infinity;
        for (let k = 0; k < 5; k++) {
            const c = cv.matFromArray(n, 1, cv.CV_32FC2, start);
            const t0 = performance.now();
            f(gray, c, new cv.Size(9, 9), new cv.Size(-1, -1), crit);
            best = Math.min(best, performance.now() - t0);
            c.delete();
        }
        us[name] = 1000 * best / n;
        console.log(name + ': ' + us[name].toFixed(1) + ' us per corner');
    }
    console.log('ratio to cv.cornerSubPix: ' + (us['cv.cornerSubPixModel'] / us['cv.cornerSubPix']).toFixed(2) + 'x');
})();
