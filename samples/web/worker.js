// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The page's Web Worker: loads opencv.js (with the subpix module), decodes the photos, detects the
// board and runs the calibration of calibrate.js, so that the page stays responsive. Messages in:
//   {type: 'run', files: [File|Blob with a name], board: {width, height}}
// out: {type: 'ready', version} | {type: 'progress', text, done, total} | {type: 'warning', text}
//      | {type: 'result', result} | {type: 'error', text}
'use strict';
importScripts('opencv.js', 'calibrate.js');

let cvReady = Promise.resolve(self.cv).then((cv) => {
    self.cvModule = cv;
    postMessage({type: 'ready', version: cv.getBuildInformation ? cv.getBuildInformation().split('\n')[1].trim() : ''});
    return cv;
}, (e) => { postMessage({type: 'error', text: 'opencv.js failed to load: ' + e}); throw e; });

// a file's pixels as an 8-bit gray cv.Mat (RGBA from the browser's decoder, then cv.COLOR_RGBA2GRAY:
// a gray JPEG such as OpenCV's left*.jpg decodes to R = G = B = its gray levels, exactly)
async function decodeGray(cv, file) {
    let bitmap;
    try {
        bitmap = await createImageBitmap(file, {colorSpaceConversion: 'none', premultiplyAlpha: 'none'});
    } catch (e) {
        return null;
    }
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = canvas.getContext('2d', {willReadFrequently: true});
    ctx.drawImage(bitmap, 0, 0);
    bitmap.close();
    const rgba = cv.matFromImageData(ctx.getImageData(0, 0, canvas.width, canvas.height));
    const gray = new cv.Mat();
    cv.cvtColor(rgba, gray, cv.COLOR_RGBA2GRAY);
    rgba.delete();
    return gray;
}

async function run(files, board) {
    const cv = await cvReady;
    const SC = self.SubpixCalibration;
    const views = [];
    let size = null;
    const warnings = [];
    const warn = (text) => { warnings.push(text); postMessage({type: 'warning', text: text}); };
    try {
        for (let i = 0; i < files.length; i++) {
            const f = files[i];
            postMessage({type: 'progress', text: 'detecting the board in ' + f.name, done: i, total: files.length});
            const gray = await decodeGray(cv, f);
            if (!gray) { warn(f.name + ' is not an image this browser can decode: skipped'); continue; }
            if (size && (gray.cols !== size.width || gray.rows !== size.height)) {
                warn(f.name + ' is ' + gray.cols + 'x' + gray.rows + ', the first photo ' + size.width + 'x' + size.height +
                     ': skipped (one camera, one image size)');
                gray.delete(); continue;
            }
            const corners = SC.detect(cv, gray, board);
            if (!corners) {
                warn('no ' + board.width + 'x' + board.height + ' board found in ' + f.name + ': skipped');
                gray.delete(); continue;
            }
            size = {width: gray.cols, height: gray.rows};
            views.push({name: f.name, gray: gray, corners: corners});
        }
        if (views.length < 3) {
            let text = views.length + ' photo(s) with the board, at least 3 are needed.';
            if (files.length >= 3 && views.length === 0 && warnings.every((w) => w.startsWith('no ')))
                text += ' No photo shows a ' + board.width + 'x' + board.height + ' board: is that the board\'s size in ' +
                        'inner corners (OpenCV\'s left*.jpg: 9x6)?';
            postMessage({type: 'error', text: text});
            return;
        }
        const result = SC.run(cv, views, board, size, (name, v, n) =>
            postMessage({type: 'progress', text: name + ': view ' + (v + 1) + '/' + n, done: v, total: n}));
        result.warnings = warnings;
        result.yaml = SC.toYaml(result);
        result.json = SC.toJson(result);
        postMessage({type: 'result', result: result});
    } catch (e) {
        postMessage({type: 'error', text: 'calibration failed: ' + SC.errorText(cv, e)});
    } finally {
        for (const v of views) v.gray.delete();
    }
}

onmessage = (ev) => {
    if (ev.data.type === 'run') run(ev.data.files, ev.data.board);
};
