// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The main job's calibration (samples/subpix_calibrate.cpp) on opencv.js: detect the board, refine
// the corners with a method, calibrate (cv.calibrateCameraExtended); the model method in rounds
// (refine, leave out the corners the self-check rejects, calibrate, then refine again with the
// calibrated lens until the RMS stops falling). The same constants and the same calls as the C++
// sample, so the page's figures are the main job's. Used by worker.js; loads in node too.
(function (root) {
'use strict';

// cv.TermCriteria(COUNT + EPS, 100, 1e-4): the sample's kCrit
const CRITERIA = {type: 3, maxCount: 100, epsilon: 1e-4};
// at most this many rounds; a round that does not lower the RMS by MIN_RMS_GAIN (relative) ends them
const MAX_ROUNDS = 5;
const MIN_RMS_GAIN = 0.001;

const METHODS = [
    {name: 'none', kind: 'none'},
    {name: 'cv.cornerSubPix', kind: 'gradient'},
    {name: 'cv.cornerSubPixModel', kind: 'model'},
];

// calls f with the Mats made by make and deletes them after, whatever f does
function withMats(cv, count, f) {
    const mats = [];
    for (let i = 0; i < count; i++) mats.push(new cv.Mat());
    try { return f(...mats); } finally { for (const m of mats) m.delete(); }
}

// the refinement window (winSize) for corners `spacing` px apart: half of it minus one pixel, in 2..15
// (samples_utility.hpp windowForSpacing)
function windowForSpacing(spacing) {
    return Math.max(2, Math.min(15, Math.floor(spacing / 2) - 1));
}

// the smallest distance between neighbouring corners of every view (findChessboardCorners order)
function windowFromSpacing(views, board) {
    let dmin = 1e9;
    for (const c of views) {
        for (let j = 0; j < board.height; j++) {
            for (let i = 0; i < board.width; i++) {
                const k = j * board.width + i;
                if (i + 1 < board.width) dmin = Math.min(dmin, Math.hypot(c[2 * k] - c[2 * k + 2], c[2 * k + 1] - c[2 * k + 3]));
                if (j + 1 < board.height) {
                    const n = k + board.width;
                    dmin = Math.min(dmin, Math.hypot(c[2 * k] - c[2 * n], c[2 * k + 1] - c[2 * n + 1]));
                }
            }
        }
    }
    return windowForSpacing(dmin);
}

// the board's corners (x fastest, unit squares): Float32Array x, y, z
function boardPoints(board) {
    const p = new Float32Array(3 * board.width * board.height);
    for (let j = 0; j < board.height; j++)
        for (let i = 0; i < board.width; i++) { const k = j * board.width + i; p[3 * k] = i; p[3 * k + 1] = j; }
    return p;
}

// cv.findChessboardCorners as the sample calls it: Float32Array x, y per corner, or null
function detect(cv, gray, board) {
    return withMats(cv, 1, (corners) => {
        const found = cv.findChessboardCorners(gray, new cv.Size(board.width, board.height), corners,
                                               cv.CALIB_CB_ADAPTIVE_THRESH + cv.CALIB_CB_NORMALIZE_IMAGE);
        return found ? Float32Array.from(corners.data32F) : null;
    });
}

function pointsMat(cv, xy) { return cv.matFromArray(xy.length / 2, 1, cv.CV_32FC2, Array.from(xy)); }

// cv.calibrateCameraExtended on per-view lists (Float32Array object xyz, image xy): the rms, the
// intrinsics with their standard deviations, per-view RMS and the residual of every corner
function calibrate(cv, objs, pts, size) {
    const ov = new cv.MatVector(), iv = new cv.MatVector();
    const rv = new cv.MatVector(), tv = new cv.MatVector();
    try {
        for (let v = 0; v < pts.length; v++) {
            const o = cv.matFromArray(objs[v].length / 3, 1, cv.CV_32FC3, Array.from(objs[v]));
            const p = pointsMat(cv, pts[v]);
            ov.push_back(o); iv.push_back(p); o.delete(); p.delete();
        }
        return withMats(cv, 6, (K, D, stdIn, stdEx, perView, proj) => {
            let rms;
            try {
                rms = cv.calibrateCameraExtended(ov, iv, new cv.Size(size.width, size.height), K, D, rv, tv,
                                                 stdIn, stdEx, perView, 0);
            } catch (e) {
                return {rms: -1, error: errorText(cv, e)};
            }
            const residuals = [];
            for (let v = 0; v < pts.length; v++) {
                const r = rv.get(v), t = tv.get(v);
                cv.projectPoints(ov.get(v), r, t, K, D, proj);
                r.delete(); t.delete();
                const q = proj.data32F.length ? proj.data32F : proj.data64F;
                for (let i = 0; i < pts[v].length / 2; i++)
                    residuals.push([pts[v][2 * i] - q[2 * i], pts[v][2 * i + 1] - q[2 * i + 1]]);
            }
            return {
                rms: rms,
                K: Array.from(K.data64F), D: Array.from(D.data64F), std: Array.from(stdIn.data64F.slice(0, 6)),
                perView: Array.from(perView.data64F), residuals: residuals,
            };
        });
    } finally {
        ov.delete(); iv.delete(); rv.delete(); tv.delete();
    }
}

// a C++ exception caught in JS (opencv.js built with exceptions): its message
function errorText(cv, e) {
    if (typeof e === 'number' && cv.exceptionFromPtr) return cv.exceptionFromPtr(e).msg;
    return e && e.message ? e.message : String(e);
}

// one method on every view; `lens` (a calibration) for the model's rounds after the first
function refineViews(cv, method, views, win, lens, progress) {
    const out = {pts: [], objs: [], removed: 0, ms: 0, first: null};
    const winSize = new cv.Size(win, win), zero = new cv.Size(-1, -1);
    views.forEach((view, v) => {
        if (progress) progress(method.name, v, views.length);
        const c = pointsMat(cv, view.corners);
        try {
            if (method.kind === 'none') {
                out.pts.push(view.corners); out.objs.push(view.object);
                return;
            }
            if (method.kind === 'gradient') {
                const t0 = performance.now();
                cv.cornerSubPix(view.gray, c, winSize, zero, CRITERIA);
                out.ms += performance.now() - t0;
                out.pts.push(Float32Array.from(c.data32F)); out.objs.push(view.object);
                return;
            }
            withMats(cv, 2, (res, w) => {
                const prm = new cv.CornerModelParams();
                let K = null, D = null;
                try {
                    if (lens) {
                        K = cv.matFromArray(3, 3, cv.CV_64F, lens.K); D = cv.matFromArray(1, lens.D.length, cv.CV_64F, lens.D);
                        prm.cameraMatrix = K; prm.distCoeffs = D;
                    }
                    const t0 = performance.now();
                    cv.cornerSubPixModelEx(view.gray, c, winSize, zero, CRITERIA, res, prm);
                    cv.cornerWeights(res, w);
                    out.ms += performance.now() - t0;
                } finally {
                    prm.delete(); if (K) K.delete(); if (D) D.delete();
                }
                const xy = c.data32F, wt = w.data64F, cols = res.cols, r = res.data64F;
                const kp = [], ko = [];
                for (let i = 0; i < wt.length; i++) {
                    if (wt[i] > 0) { kp.push(xy[2 * i], xy[2 * i + 1]); ko.push(...view.object.subarray(3 * i, 3 * i + 3)); }
                }
                out.removed += wt.length - kp.length / 2;
                out.pts.push(Float32Array.from(kp)); out.objs.push(Float32Array.from(ko));
                if (v === 0) {
                    // the first view's corners for the overlay: position, not fitted, fit RMSE, weight
                    out.first = [];
                    for (let i = 0; i < wt.length; i++)
                        out.first.push({x: xy[2 * i], y: xy[2 * i + 1], failed: r[i * cols + cv.CORNER_COL_STATUS] >= cv.CORNER_FAILED,
                                        rmse: r[i * cols + cv.CORNER_COL_RMSE], weight: wt[i]});
                }
            });
        } finally {
            c.delete();
        }
    });
    return out;
}

// the whole job on views [{name, gray (cv.Mat CV_8UC1), corners (detect's)}] of one size
function run(cv, views, board, size, progress) {
    const object = boardPoints(board);
    for (const v of views) v.object = object;
    const win = windowFromSpacing(views.map((v) => v.corners), board);
    const result = {board: board, imageSize: size, win: win, views: views.map((v) => v.name), methods: [], rounds: []};
    for (const m of METHODS) {
        let best = null;
        for (let round = 1; round <= (m.kind === 'model' ? MAX_ROUNDS : 1); round++) {
            const r = refineViews(cv, m, views, win, round > 1 ? best.cal : null, progress);
            const cal = calibrate(cv, r.objs, r.pts, size);
            if (m.kind === 'model')
                result.rounds.push({round: round, method: m.name, lens: round === 1 ? 'none' : "previous round's",
                                    rms: cal.rms, removed: r.removed, ms: r.ms});
            if (round > 1 && !(cal.rms >= 0 && cal.rms < best.cal.rms * (1 - MIN_RMS_GAIN))) break;
            best = {cal: cal, removed: r.removed, ms: round === 1 ? r.ms : best.ms, rounds: round,
                    first: r.first || (best && best.first)};
            if (cal.rms < 0) break;
        }
        result.methods.push({name: m.name, kind: m.kind, rms: best.cal.rms, error: best.cal.error, K: best.cal.K, D: best.cal.D,
                             std: best.cal.std, perView: best.cal.perView, residuals: best.cal.residuals,
                             removed: m.kind === 'model' ? best.removed : null, rounds: best.rounds, ms: best.ms,
                             first: best.first});
    }
    return result;
}

// the calibration of the method with the lowest RMS (the refiners only), as the sample writes it:
// OpenCV's YAML (cv.FileStorage reads it) and JSON
function bestMethod(result) {
    let best = null;
    for (const m of result.methods)
        if (m.kind !== 'none' && m.rms >= 0 && (!best || m.rms < best.rms)) best = m;
    return best;
}

function toYaml(result) {
    const m = bestMethod(result);
    const mat = (rows, cols, data) => '!!opencv-matrix\n   rows: ' + rows + '\n   cols: ' + cols + '\n   dt: d\n   data: [ ' +
        data.map((x) => x.toPrecision(17)).join(', ') + ' ]\n';
    return '%YAML:1.0\n---\nmethod: "' + m.name + '"\nimage_width: ' + result.imageSize.width + '\nimage_height: ' +
        result.imageSize.height + '\ndistortion_model: standard\ncamera_matrix: ' + mat(3, 3, m.K) +
        'distortion_coefficients: ' + mat(1, m.D.length, m.D) + 'rms: ' + m.rms.toPrecision(17) + '\n';
}

function toJson(result) {
    const m = bestMethod(result);
    return JSON.stringify({method: m.name, image_width: result.imageSize.width, image_height: result.imageSize.height,
                           distortion_model: 'standard', camera_matrix: [m.K.slice(0, 3), m.K.slice(3, 6), m.K.slice(6, 9)],
                           distortion_coefficients: m.D, rms: m.rms, views: result.views}, null, 2);
}

const api = {CRITERIA, MAX_ROUNDS, MIN_RMS_GAIN, METHODS, windowForSpacing, windowFromSpacing, detect, calibrate,
             run, bestMethod, toYaml, toJson, errorText};
if (typeof module === 'object' && module.exports) module.exports = api;
else root.SubpixCalibration = api;
})(typeof self !== 'undefined' ? self : this);
