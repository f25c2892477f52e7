// The module's functions in opencv.js, under node: node test_bindings.js <opencv.js>
// On an exact render (cv.renderChessboard) with seeded noise, against the exact corners
// (cv.projectChessboardCorners): cv.cornerSubPixModel refines in place with the cv2 call's meaning;
// cv.cornerSubPixModelEx with cv.CornerModelParams gives the same corners and its result rows;
// cv.cornerWeights and cv.solvePnPWeighted answer; a bad argument throws an
// error that carries OpenCV's message; calibrate.js's pipeline recovers a rendered camera.
// Prints a line per check; exit code 1 on a failure.
'use strict';
const path = require('path');
const cvPath = path.resolve(process.argv[2] || 'opencv.js');
let failures = 0;
function check(ok, what) {
    console.log((ok ? 'ok     ' : 'FAILED ') + what);
    if (!ok) failures++;
}

// a seeded normal generator (Box-Muller on a 32-bit LCG)
function rng(seed) {
    let s = seed >>> 0;
    const u = () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) + 0.5) / 4294967296;
    return () => Math.sqrt(-2 * Math.log(u())) * Math.cos(2 * Math.PI * u());
}

function view(cv, K, rvec, tvec, board, noise, seed, supersample) {
    const img = new cv.Mat(), truth = new cv.Mat(), none = new cv.Mat();
    const size = {width: 640, height: 480};
    cv.renderChessboard(img, new cv.Rect(0, 0, size.width, size.height), K, none, rvec, tvec, new cv.Size(board.width + 1, board.height + 1),
                        1.0, 40, 210, 1.2, supersample, false);
    cv.projectChessboardCorners(truth, K, none, rvec, tvec, new cv.Size(board.width + 1, board.height + 1), 1.0, false);
    const g = rng(seed), d = img.data32F;
    for (let i = 0; i < d.length; i++) d[i] = Math.min(255, Math.max(0, Math.round(d[i] + noise * g())));
    const gray = new cv.Mat();
    img.convertTo(gray, cv.CV_8U);
    img.delete(); none.delete();
    return {gray: gray, truth: Array.from(truth.data64F), truthMat: truth};
}

async function main() {
    const cv = await require(cvPath);
    const board = {width: 9, height: 6};
    const K = cv.matFromArray(3, 3, cv.CV_64F, [600, 0, 320, 0, 600, 240, 0, 0, 1]);
    const rvec = cv.matFromArray(3, 1, cv.CV_64F, [0.25, -0.3, 0.05]), tvec = cv.matFromArray(3, 1, cv.CV_64F, [-4.5, -3, 14]);
    // (16 samples per pixel side: the render's own error is far below the corners' noise)
    const v = view(cv, K, rvec, tvec, board, 2.0, 7, 16);
    const n = v.truth.length / 2;
    // starts 0.6 px off the truth, as a detector's
    const start = [];
    for (let i = 0; i < n; i++) start.push(v.truth[2 * i] + 0.6 * Math.cos(i), v.truth[2 * i + 1] + 0.6 * Math.sin(i));
    const crit = new cv.TermCriteria(cv.TermCriteria_COUNT + cv.TermCriteria_EPS, 100, 1e-4);
    const win = new cv.Size(5, 5), zero = new cv.Size(-1, -1);
    const rms = (m) => { let e = 0; for (let i = 0; i < n; i++) e += (m[2 * i] - v.truth[2 * i]) ** 2 + (m[2 * i + 1] - v.truth[2 * i + 1]) ** 2; return Math.sqrt(e / n); };

    const cm = cv.matFromArray(n, 1, cv.CV_32FC2, start), cg = cv.matFromArray(n, 1, cv.CV_32FC2, start);
    cv.cornerSubPixModel(v.gray, cm, win, zero, crit);
    cv.cornerSubPix(v.gray, cg, win, zero, crit);
    const eModel = rms(cm.data32F), eGrad = rms(cg.data32F);
    check(eModel < 0.05 && eModel < eGrad,
          'cv.cornerSubPixModel refines in place: RMS %m px from 0.6 px (cv.cornerSubPix %g px)'.replace('%m', eModel.toFixed(4)).replace('%g', eGrad.toFixed(4)));

    const ce = cv.matFromArray(n, 1, cv.CV_32FC2, start), res = new cv.Mat(), prm = new cv.CornerModelParams();
    check(prm.model === cv.CORNER_MODEL_EXACT && prm.neighbourCells === true && Math.abs(prm.tanhRho - 1.203) < 1e-12,
          'cv.CornerModelParams() has the C++ defaults (model EXACT, neighbourCells, tanhRho 1.203)');
    cv.cornerSubPixModelEx(v.gray, ce, win, zero, crit, res, prm);
    let same = true;
    for (let i = 0; i < 2 * n; i++) same = same && ce.data32F[i] === cm.data32F[i];
    check(same && res.rows === n && res.cols === cv.CORNER_RESULT_COLS,
          'cv.cornerSubPixModelEx: the same corners, ' + res.rows + 'x' + res.cols + ' result rows');
    let refined = 0;
    for (let i = 0; i < n; i++) refined += res.data64F[i * res.cols + cv.CORNER_COL_STATUS] < cv.CORNER_FAILED;
    check(refined === n, 'every corner refined by the model (' + refined + '/' + n + ')');
    // the covariance column against the errors: the mean Mahalanobis d^2 of 2 degrees of freedom is about 2
    let d2 = 0;
    for (let i = 0; i < n; i++) {
        const r = res.data64F.subarray(i * res.cols, (i + 1) * res.cols);
        const ex = ce.data32F[2 * i] - v.truth[2 * i], ey = ce.data32F[2 * i + 1] - v.truth[2 * i + 1];
        const a = r[cv.CORNER_COL_COV_XX], b = r[cv.CORNER_COL_COV_XY], c = r[cv.CORNER_COL_COV_YY], det = a * c - b * b;
        d2 += (c * ex * ex - 2 * b * ex * ey + a * ey * ey) / det;
    }
    d2 /= n;
    check(d2 > 0.8 && d2 < 4, 'the covariance column tells the error: mean d^2 ' + d2.toFixed(2) + ' (2 expected)');
    const w = new cv.Mat();
    cv.cornerWeights(res, w);
    check(w.rows === n && Array.from(w.data64F).every((x) => x === 0 || x === 1), 'cv.cornerWeights: ' + w.rows + ' boxplot weights of 0 or 1');

    // the pose from the refined corners, weighted by their covariances
    const obj = [];
    for (let j = 1; j <= board.height; j++) for (let i = 1; i <= board.width; i++) obj.push(i, j, 0);
    const om = cv.matFromArray(n, 1, cv.CV_64FC3, obj), cov = new cv.Mat(n, 4, cv.CV_64F);
    for (let i = 0; i < n; i++) {
        const r = res.data64F.subarray(i * res.cols, (i + 1) * res.cols);
        cov.data64F.set([r[cv.CORNER_COL_COV_XX], r[cv.CORNER_COL_COV_XY], r[cv.CORNER_COL_COV_XY], r[cv.CORNER_COL_COV_YY]], 4 * i);
    }
    const rv = new cv.Mat(), tv = new cv.Mat();
    const ok = cv.solvePnPWeighted(om, ce, K, new cv.Mat(), cov, rv, tv, false, crit);
    const dt = Math.hypot(tv.data64F[0] + 4.5, tv.data64F[1] + 3, tv.data64F[2] - 14);
    check(ok && dt < 0.01, 'cv.solvePnPWeighted: translation within ' + dt.toExponential(1) + ' of the truth');

    // bad input: a JS error with OpenCV's message
    let msg = '';
    try { cv.cornerSubPixModel(v.gray, cm, new cv.Size(1, 1), zero, crit); } catch (e) {
        msg = typeof e === 'number' ? cv.exceptionFromPtr(e).msg : String(e.message || e);
    }
    check(/winSize.width must be at least 2/.test(msg), 'winSize 1 throws: "' + msg.split('\n').find((l) => /winSize/.test(l)) + '"');
    msg = '';
    try { cv.cornerSubPixModel(new cv.Mat(), cm, win, zero, crit); } catch (e) {
        msg = typeof e === 'number' ? cv.exceptionFromPtr(e).msg : String(e.message || e);
    }
    check(/the image is empty/.test(msg), 'an empty image throws: "the image is empty"');
    // and the module still works after the errors
    const again = cv.matFromArray(n, 1, cv.CV_32FC2, start);
    cv.cornerSubPixModel(v.gray, again, win, zero, crit);
    check(again.data32F[0] === cm.data32F[0], 'the same result after the errors');

    // calibrate.js on rendered views: the camera recovered
    const SC = require(path.join(__dirname, '../../samples/web/calibrate.js'));
    const views = [];
    const poses = [[0.25, -0.3, 0.05, -4.5, -3, 14], [-0.3, 0.2, 0.1, -4, -3.5, 13], [0.1, 0.4, -0.2, -5, -2.5, 15],
                   [-0.2, -0.35, 0.3, -4.2, -3.2, 12.5], [0.35, 0.1, -0.1, -4.8, -2.8, 14.5], [0.05, -0.1, 0.3, -4.5, -3.5, 13.5]];
    poses.forEach((p, k) => {
        const r = cv.matFromArray(3, 1, cv.CV_64F, p.slice(0, 3)), t = cv.matFromArray(3, 1, cv.CV_64F, p.slice(3));
        const vv = view(cv, K, r, t, board, 2.0, 100 + k, 4);
        const corners = SC.detect(cv, vv.gray, board);
        if (corners) views.push({name: 'view' + k, gray: vv.gray, corners: corners});
        else console.log('       no board found in view ' + k);
        r.delete(); t.delete(); vv.truthMat.delete();
    });
    check(views.length === poses.length, 'cv.findChessboardCorners finds the board in ' + views.length + '/' + poses.length + ' rendered views');
    const out = SC.run(cv, views, board, {width: 640, height: 480});
    const model = out.methods.find((m) => m.kind === 'model'), grad = out.methods.find((m) => m.kind === 'gradient');
    check(model.rms > 0 && model.rms < grad.rms && Math.abs(model.K[0] - 600) < 1 && Math.abs(model.K[2] - 320) < 1,
          'calibrate.js: model RMS ' + model.rms.toFixed(4) + ' px (cv.cornerSubPix ' + grad.rms.toFixed(4) + '), fx ' +
          model.K[0].toFixed(2) + ' (600), cx ' + model.K[2].toFixed(2) + ' (320)');
    check(/camera_matrix: !!opencv-matrix/.test(SC.toYaml(out)) && JSON.parse(SC.toJson(out)).camera_matrix.length === 3,
          'calibrate.js writes the YAML and JSON');
    console.log('js bindings: ' + failures + ' failed');
    process.exit(failures ? 1 : 0);
}

main().catch((e) => { console.log('FAILED ' + (e && e.stack || e)); process.exit(1); });
