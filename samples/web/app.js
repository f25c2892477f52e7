// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The page: photos in (drop, file chooser or OpenCV's left*.jpg served beside the page in data/),
// the work to worker.js, the results out (the main job's tables, the overlay of the first view,
// the residual plot, the calibration as YAML and JSON). The last result is window.subpixResult and
// body[data-state] is loading | ready | running | done | failed (for scripts/test_web.sh).
'use strict';
(function () {
const $ = (id) => document.getElementById(id);
const SAMPLE = ['01', '02', '03', '04', '05', '06', '07', '08', '09', '11', '12', '13', '14'].map((n) => 'left' + n + '.jpg');
let files = [];
let ready = false;
const worker = new Worker('worker.js');

function setState(state, text) {
    document.body.dataset.state = state;
    if (text !== undefined) $('status').textContent = text;
    $('go').disabled = !ready || state === 'running' || files.length === 0;
}

function message(kind, text) {
    const li = document.createElement('li');
    li.className = kind; li.textContent = text;
    $('messages').appendChild(li);
}

function setFiles(list) {
    files = Array.from(list);
    $('chosen').textContent = files.length ? files.length + ' photo(s): ' + files.map((f) => f.name).join(', ') : 'no photos yet';
    setState(document.body.dataset.state === 'loading' ? 'loading' : 'ready');
}

// ---- input
$('files').addEventListener('change', (e) => setFiles(e.target.files));
const drop = $('drop');
drop.addEventListener('dragover', (e) => { e.preventDefault(); drop.classList.add('over'); });
drop.addEventListener('dragleave', () => drop.classList.remove('over'));
drop.addEventListener('drop', (e) => { e.preventDefault(); drop.classList.remove('over'); setFiles(e.dataTransfer.files); });
$('sample').addEventListener('click', async () => {
    try {
        const blobs = await Promise.all(SAMPLE.map(async (name) => {
            const r = await fetch('data/' + name);
            if (!r.ok) throw new Error(name + ': HTTP ' + r.status);
            return new File([await r.blob()], name, {type: 'image/jpeg'});
        }));
        $('bw').value = 9; $('bh').value = 6;
        setFiles(blobs);
    } catch (e) {
        message('error', "OpenCV's left*.jpg are not served beside this page (data/): " + e.message);
    }
});
$('go').addEventListener('click', () => {
    const board = {width: parseInt($('bw').value, 10), height: parseInt($('bh').value, 10)};
    $('messages').textContent = '';
    if (!(board.width >= 2 && board.height >= 2)) { message('error', 'the board needs at least 2x2 inner corners'); return; }
    $('output').hidden = true;
    $('progress').hidden = false; $('progress').value = 0;
    setState('running', 'working…');
    worker.postMessage({type: 'run', files: files, board: board});
});

// ---- the worker's messages
worker.onmessage = (ev) => {
    const m = ev.data;
    if (m.type === 'ready') { ready = true; setState('ready', 'opencv.js ready'); }
    else if (m.type === 'progress') {
        $('status').textContent = m.text;
        $('progress').value = m.total ? (m.done + 1) / m.total : 0;
    } else if (m.type === 'warning') message('warning', m.text);
    else if (m.type === 'error') {
        message('error', m.text);
        $('progress').hidden = true;
        setState('failed', 'failed');
    } else if (m.type === 'result') {
        $('progress').hidden = true;
        show(m.result).then(() => { window.subpixResult = m.result; setState('done', 'done'); });
    }
};
worker.onerror = (e) => { message('error', 'the worker stopped: ' + e.message); setState('failed', 'failed'); };

// ---- results
const fmt = (x, d) => x.toFixed(d);
const withStd = (x, sd, d) => (isFinite(sd) ? fmt(x, d) + '±' + fmt(sd, d) : fmt(x, d));

function fillTable(table, head, rows) {
    table.textContent = '';
    const tr = table.insertRow();
    for (const h of head) { const th = document.createElement('th'); th.textContent = h; tr.appendChild(th); }
    for (const row of rows) {
        const r = table.insertRow();
        for (const c of row) r.insertCell().textContent = c;
    }
}

async function show(res) {
    $('summary').textContent = res.views.length + ' views, board ' + res.board.width + 'x' + res.board.height + ', window ' +
        (2 * res.win + 1) + 'x' + (2 * res.win + 1) + ' (winSize ' + res.win + '), image ' + res.imageSize.width + 'x' +
        res.imageSize.height + (res.warnings.length ? '; ' + res.warnings.length + ' photo(s) skipped' : '');
    fillTable($('table'), ['method', 'RMS reproj. px', 'fx', 'fy', 'cx', 'cy', 'k1', 'k2', 'removed by self-check', 'rounds', 'refine ms'],
        res.methods.map((m) => m.rms < 0 ? [m.name, '(calibration failed: ' + m.error + ')'] : [
            m.name, fmt(m.rms, 4), withStd(m.K[0], m.std[0], 2), withStd(m.K[4], m.std[1], 2), withStd(m.K[2], m.std[2], 2),
            withStd(m.K[5], m.std[3], 2), withStd(m.D[0], m.std[4], 4), withStd(m.D[1], m.std[5], 4),
            m.removed === null ? '–' : String(m.removed), String(m.rounds), fmt(m.ms, 1)]));
    fillTable($('rounds'), ['round', 'method', 'lens', 'RMS reproj. px', 'removed by self-check', 'refine ms'],
        res.rounds.map((r) => [String(r.round), r.method, r.lens, fmt(r.rms, 4), String(r.removed), fmt(r.ms, 1)]));
    fillTable($('perview'), ['view'].concat(res.methods.map((m) => m.name)),
        res.views.map((name, v) => [name].concat(res.methods.map((m) => (m.perView ? fmt(m.perView[v], 3) : '–')))));
    $('yaml').href = URL.createObjectURL(new Blob([res.yaml], {type: 'application/x-yaml'}));
    $('json').href = URL.createObjectURL(new Blob([res.json], {type: 'application/json'}));
    await drawOverlay(res);
    drawResiduals(res);
    $('output').hidden = false;
}

// the first view with its corners coloured by the self-check (as the main job's overlay.png)
async function drawOverlay(res) {
    const model = res.methods.find((m) => m.kind === 'model');
    const file = files.find((f) => f.name === res.views[0]);
    const bitmap = await createImageBitmap(file);
    const cvs = $('overlay');
    cvs.width = bitmap.width; cvs.height = bitmap.height;
    const ctx = cvs.getContext('2d');
    ctx.drawImage(bitmap, 0, 0);
    ctx.font = '10px sans-serif';
    ctx.lineWidth = 2;
    for (const c of (model && model.first) || []) {
        const col = c.failed ? '#888' : c.weight > 0 ? '#0c0' : '#f00';
        ctx.strokeStyle = col; ctx.fillStyle = col;
        ctx.beginPath(); ctx.arc(c.x, c.y, 6, 0, 2 * Math.PI); ctx.stroke();
        if (!c.failed) ctx.fillText(c.rmse.toFixed(1), c.x + 7, c.y - 7);
    }
}

// one panel per method: every corner's residual, full scale +-1 px, a circle at the mean error
function drawResiduals(res) {
    const S = 300, H = 40, methods = res.methods.filter((m) => m.rms >= 0);
    const cvs = $('residuals');
    cvs.width = S * methods.length; cvs.height = S + H;
    const ctx = cvs.getContext('2d');
    ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, cvs.width, cvs.height);
    methods.forEach((m, k) => {
        const cx = k * S + S / 2, cy = H + S / 2, scale = S / 2;
        ctx.strokeStyle = '#ccc'; ctx.lineWidth = 1;
        ctx.strokeRect(k * S + 0.5, H + 0.5, S - 1, S - 1);
        ctx.beginPath(); ctx.moveTo(k * S, cy); ctx.lineTo(k * S + S, cy); ctx.moveTo(cx, H); ctx.lineTo(cx, H + S); ctx.stroke();
        let mean = 0;
        ctx.fillStyle = '#c00';
        for (const [dx, dy] of m.residuals) {
            mean += Math.hypot(dx, dy);
            ctx.fillRect(cx + dx * scale - 1, cy + dy * scale - 1, 2, 2);
        }
        mean /= Math.max(1, m.residuals.length);
        ctx.strokeStyle = '#090'; ctx.lineWidth = 2;
        ctx.beginPath(); ctx.arc(cx, cy, mean * scale, 0, 2 * Math.PI); ctx.stroke();
        ctx.fillStyle = '#000'; ctx.font = '13px sans-serif';
        ctx.fillText(m.name, k * S + 6, 16);
        ctx.fillText('mean ' + mean.toFixed(3) + ' px, RMS ' + m.rms.toFixed(4) + ' px', k * S + 6, 33);
    });
}
})();
