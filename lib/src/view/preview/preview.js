// The preview page's script: draws frame k of the embedded stream on the SVG face at k / fps
// seconds, follows the audio's clock while it plays, and offers window.fapgen (docs/preview.md).
"use strict";
(function() {
const data = JSON.parse(document.getElementById("fapgen-data").textContent);
const fps = data.fps;
const frames = Math.max(1, data.frames);

// The drawn face's FAP units, in SVG px: a distance of the neutral face over 1024.
const FAPU = {
    MNS : 45 / 1024,
    MW : 84 / 1024,
    ENS : 60 / 1024,
    ES : 100 / 1024,
    IRISD : 20 / 1024
};
const AU = 1e-5;            // radians
const HEAD_RADIUS = 140;    // px from the neck's axis to the face: how far pitch and yaw move it
const ROLL_PIVOT = "0 160"; // the neck
const MOUTH_Y = 75, MOUTH_HALF = 42, LIP_UPPER = 10, LIP_LOWER = 12;
const EYE_Y = -30, EYE_HALF = 24, EYE_OPEN = 20; // the neutral lids touch the iris (20 px)
const BROW_Y = -52;
const EYEBALL_RADIUS = 24; // px from the eyeball's centre to the iris: how far 23-26 move it
const CHEEK_Y = 30, CHEEK_RX = 18;

// ------------------------------------------------------------------------------ the data
const tracks = new Map(); // FAP number -> values per frame (null where a frame leaves it)
const info = new Map();   // FAP number -> {name, unit}
for (const t of data.faps) {
    tracks.set(t.fap, t.values);
    info.set(t.fap, {name : t.name, unit : t.unit});
}
const visemes = data.visemes; // per frame [select1, select2, blend] or null; null when none
const lipFaps = data.lipFaps;
// FAP 2 per frame [select1, intensity1, select2, intensity2] or null; null when none.
const expressions = data.expressions;
const EXPRESSION_NAMES = [ "neutral", "joy", "sadness", "anger", "fear", "disgust", "surprise" ];
// How the page shows FAP 2 (it renders expressions itself, as Greta and visage do): each
// expression's low-level FAPs at intensity 63, scaled by intensity / 63; two selects add.
const EXPRESSION_SHAPES = {
    1 : {
        6 : 110,
        7 : 110,
        12 : 150,
        13 : 150,
        41 : 150,
        42 : 150,
        53 : 110,
        54 : 110,
        59 : 150,
        60 : 150
    },
    2 : {
        12 : -100,
        13 : -100,
        59 : -100,
        60 : -100,
        19 : 150,
        20 : 150,
        31 : 150,
        32 : 150,
        35 : -60,
        36 : -60
    },
    3 : {
        31 : -150,
        32 : -150,
        33 : -120,
        34 : -120,
        35 : -40,
        36 : -40,
        19 : -60,
        20 : -60,
        12 : -40,
        13 : -40
    },
    4 : {
        31 : 300,
        32 : 300,
        33 : 250,
        34 : 250,
        35 : 200,
        36 : 200,
        19 : -150,
        20 : -150,
        6 : 60,
        7 : 60
    },
    5 : {
        12 : -60,
        13 : -60,
        59 : -60,
        60 : -60,
        31 : -100,
        32 : -100,
        41 : 80,
        42 : 80,
        21 : 100,
        22 : 100
    },
    6 : {31 : 350, 32 : 350, 33 : 350, 34 : 350, 35 : 300, 36 : 300, 19 : -200, 20 : -200, 3 : 200},
};
let offsets = new Map(); // the expression's FAPs in the frame being drawn
function expressionOffsets(k) {
    const out = new Map();
    const e = expressions ? expressions[k] : null;
    if (!e) return out;
    for (const [select, intensity] of [[ e[0], e[1] ], [ e[2], e[3] ]]) {
        const shape = EXPRESSION_SHAPES[select];
        if (!shape) continue;
        for (const f in shape)
            out.set(Number(f), (out.get(Number(f)) || 0) + shape[f] * intensity / 63);
    }
    return out;
}
// A FAP as drawn: the stream's value plus what its FAP 2 shows.
function val(fap, k) { return at(fap, k) + (offsets.get(fap) || 0); }
const shapes = data.visemeShapes.map((s) => s.faps);
const visemeKeys = data.visemeShapes.map((s) => s.key);

function has(fap) { return tracks.has(fap); }
function at(fap, k) {
    const v = tracks.get(fap);
    return v && v[k] != null ? v[k] : 0;
}
function animated(fap, k) {
    const v = tracks.get(fap);
    return !!v && v[k] != null;
}

// The lip FAPs of frame k: the stream's own, or its FAP 1 blended from the lip layer's viseme
// shapes (blend / 63 of select1, the rest of select2) in a frame that carries no lip FAP.
function lipValues(k) {
    const out = new Map();
    const own = lipFaps.some((f) => animated(f, k));
    const v = visemes ? visemes[k] : null;
    if (!own && v) {
        const w = v[2] / 63;
        const a = shapes[v[0]] || shapes[0], b = shapes[v[1]] || shapes[0];
        lipFaps.forEach((f, i) => out.set(f, w * a[i] + (1 - w) * b[i]));
        out.source = "viseme";
        return out;
    }
    // A FAP the stream never animates falls back on the one it derives from (8, 9 on 4; the
    // outer lip on the inner one), so that a stream of FAPs 3-5 alone still opens the mouth.
    const fallback = {
        8 : 4,
        9 : 4,
        10 : 5,
        11 : 5,
        51 : 4,
        52 : 5,
        53 : 6,
        54 : 7,
        55 : 8,
        56 : 9,
        57 : 10,
        58 : 11,
        59 : 12,
        60 : 13
    };
    const value = (f) => (has(f) || !(f in fallback) ? at(f, k) : value(fallback[f]));
    for (const f of lipFaps)
        out.set(f, value(f));
    out.source = own ? "fap" : "none";
    return out;
}

// -------------------------------------------------------------------------- the drawing
const $ = (id) => document.getElementById(id);
const el = {
    roll : $("head-roll"),
    features : $("features"),
    jaw : $("jaw"),
    mouthIn : $("mouth-in"),
    lipU : $("lip-u"),
    lipL : $("lip-l"),
    gazeL : $("gaze-l"),
    gazeR : $("gaze-r"),
    cheekL : $("cheek-l"),
    cheekR : $("cheek-r"),
    expression : $("expression"),
    browL : $("brow-l"),
    browR : $("brow-r"),
    lidTL : $("lid-tl"),
    lidBL : $("lid-bl"),
    lidTR : $("lid-tr"),
    lidBR : $("lid-br"),
};
const n = (x) => (Math.abs(x) < 5e-4 ? "0" : x.toFixed(3));
const pt = (p) => n(p[0]) + " " + n(p[1]);

// A smooth path through points (Catmull-Rom as cubic Béziers): "C c1 c2 p" per point after
// the first, so point i ends the i-th C.
function curve(points) {
    let d = "";
    for (let i = 0; i + 1 < points.length; ++i) {
        const p0 = points[Math.max(0, i - 1)], p1 = points[i], p2 = points[i + 1];
        const p3 = points[Math.min(points.length - 1, i + 2)];
        const c1 = [ p1[0] + (p2[0] - p0[0]) / 6, p1[1] + (p2[1] - p0[1]) / 6 ];
        const c2 = [ p2[0] - (p3[0] - p1[0]) / 6, p2[1] - (p3[1] - p1[1]) / 6 ];
        d += " C " + pt(c1) + " " + pt(c2) + " " + pt(p2);
    }
    return d;
}

function drawHead(k) {
    const pitch = at(48, k) * AU, yaw = at(49, k) * AU, roll = at(50, k) * AU;
    // Seen from the front, a nod moves the features down (+ pitch is down) and foreshortens
    // them; a turn to the face's left (+ yaw) moves them to the viewer's right; a roll to the
    // face's right (+) tilts the head towards the viewer's left, about the neck.
    const tx = HEAD_RADIUS * Math.sin(yaw), ty = HEAD_RADIUS * Math.sin(pitch);
    el.features.setAttribute("transform", "translate(" + n(tx) + " " + n(ty) + ") scale(" +
                                              Math.cos(yaw).toFixed(6) + " " +
                                              Math.cos(pitch).toFixed(6) + ")");
    el.roll.setAttribute("transform",
                         "rotate(" + n(-roll * 180 / Math.PI) + " " + ROLL_PIVOT + ")");
}

function drawMouth(k) {
    const f = lipValues(k);
    for (const [fap, v] of offsets)
        if (f.has(fap)) f.set(fap, f.get(fap) + v);
    const y = (fap) => f.get(fap) * FAPU.MNS; // displacement in px, + as the FAP's direction
    el.jaw.setAttribute("transform", "translate(0 " + n(y(3)) + ")");
    // Inner lips (viewer's right is the face's left): corners, then the points halfway to the
    // middle, then the middle. Upper points move down with 4, 8, 9; lower ones up with 5, 10, 11.
    const cL = [ MOUTH_HALF + f.get(6) * FAPU.MW, MOUTH_Y - y(12) ];
    const cR = [ -MOUTH_HALF - f.get(7) * FAPU.MW, MOUTH_Y - y(13) ];
    const up = [ [ -21, MOUTH_Y + y(9) ], [ 0, MOUTH_Y + y(4) ], [ 21, MOUTH_Y + y(8) ] ];
    const lo = [ [ -21, MOUTH_Y - y(11) ], [ 0, MOUTH_Y - y(5) ], [ 21, MOUTH_Y - y(10) ] ];
    for (let i = 0; i < 3; ++i) {
        // Lips pressed past each other meet halfway.
        if (lo[i][1] < up[i][1]) up[i][1] = lo[i][1] = (up[i][1] + lo[i][1]) / 2;
    }
    // Outer lips: their own FAPs (51-60) over the lips' thickness, which protrusion (16, 17)
    // fills out as a front view shows it (a lower lip drawn back under the teeth thins).
    const thickU = Math.max(2, LIP_UPPER + 0.5 * y(17)),
          thickL = Math.max(2, LIP_LOWER + 0.5 * y(16));
    const oL = [ MOUTH_HALF + 3 + f.get(53) * FAPU.MW, MOUTH_Y - y(59) ];
    const oR = [ -MOUTH_HALF - 3 - f.get(54) * FAPU.MW, MOUTH_Y - y(60) ];
    const outerUp = [
        [ -21, MOUTH_Y - thickU + y(56) ], [ 0, MOUTH_Y - thickU + y(51) ],
        [ 21, MOUTH_Y - thickU + y(55) ]
    ];
    const outerLo = [
        [ -21, MOUTH_Y + thickL - y(58) ], [ 0, MOUTH_Y + thickL - y(52) ],
        [ 21, MOUTH_Y + thickL - y(57) ]
    ];
    for (let i = 0; i < 3; ++i) {
        outerUp[i][1] = Math.min(outerUp[i][1], up[i][1] - 2);
        outerLo[i][1] = Math.max(outerLo[i][1], lo[i][1] + 2);
    }
    const innerUp = [ cR, ...up, cL ], innerLo = [ cR, ...lo, cL ];
    el.mouthIn.setAttribute("d", "M " + pt(cR) + curve(innerUp) + curve(innerLo.slice().reverse()) +
                                     " Z");
    el.lipU.setAttribute("d", "M " + pt(oR) + curve([ oR, ...outerUp, oL ]) + " L " + pt(cL) +
                                  curve(innerUp.slice().reverse()) + " Z");
    el.lipL.setAttribute("d", "M " + pt(cR) + curve(innerLo) + " L " + pt(oL) +
                                  curve([ oL, ...outerLo.slice().reverse(), oR ]) + " Z");
    return f.source;
}

function drawEyes(k) {
    // 19, 20 move the top lids down, 21, 22 the bottom lids up, in IRISD; the lids stop where
    // they meet. A lid is "M corner Q control corner Q control corner Z", its edge the second Q.
    const lid = (topFap, bottomFap, cx, top, bottom) => {
        let d1 = Math.max(-3, val(topFap, k) * FAPU.IRISD),
            d2 = Math.max(-3, val(bottomFap, k) * FAPU.IRISD);
        if (d1 + d2 > EYE_OPEN) {
            const s = EYE_OPEN / (d1 + d2);
            d1 *= s;
            d2 *= s;
        }
        const a = n(cx - EYE_HALF) + " " + EYE_Y, b = n(cx + EYE_HALF) + " " + EYE_Y;
        top.setAttribute("d", "M " + a + " Q " + cx + " " + (EYE_Y - EYE_OPEN) + " " + b + " Q " +
                                  cx + " " + n(EYE_Y - EYE_OPEN + 2 * d1) + " " + a + " Z");
        bottom.setAttribute("d", "M " + a + " Q " + cx + " " + (EYE_Y + EYE_OPEN) + " " + b +
                                     " Q " + cx + " " + n(EYE_Y + EYE_OPEN - 2 * d2) + " " + a +
                                     " Z");
    };
    lid(19, 21, 50, el.lidTL, el.lidBL);
    lid(20, 22, -50, el.lidTR, el.lidBR);
    // Brows: inner, middle and outer points up by 31/32, 33/34, 35/36 in ENS.
    const brow = (node, sign, inner, mid, outer) => {
        const y1 = BROW_Y - val(inner, k) * FAPU.ENS, ym = BROW_Y - val(mid, k) * FAPU.ENS;
        const y3 = BROW_Y - val(outer, k) * FAPU.ENS;
        node.setAttribute("d", "M " + sign * 22 + " " + n(y1) + " Q " + sign * 48 + " " +
                                   n(2 * ym - (y1 + y3) / 2) + " " + sign * 74 + " " + n(y3));
    };
    brow(el.browL, 1, 31, 33, 35);
    brow(el.browR, -1, 32, 34, 36);
    // Eyeballs: + yaw turns an eye to the face's left (the viewer's right), + pitch down, in AU.
    const gaze = (node, yawFap, pitchFap) => {
        const dx = EYEBALL_RADIUS * Math.sin(at(yawFap, k) * AU),
              dy = EYEBALL_RADIUS * Math.sin(at(pitchFap, k) * AU);
        node.setAttribute("transform", "translate(" + n(dx) + " " + n(dy) + ")");
    };
    gaze(el.gazeL, 23, 25);
    gaze(el.gazeR, 24, 26);
    // Cheeks: lifted by 41, 42 (ENS), puffed outward by 39, 40 (ES).
    const cheek = (node, puffFap, liftFap) => {
        node.setAttribute("cy", n(CHEEK_Y - val(liftFap, k) * FAPU.ENS));
        node.setAttribute("rx", n(Math.max(1, CHEEK_RX + val(puffFap, k) * FAPU.ES)));
    };
    cheek(el.cheekL, 39, 41);
    cheek(el.cheekR, 40, 42);
}

function drawExpression(k) {
    const e = expressions ? expressions[k] : null;
    let text = "\u00a0";
    if (e) {
        const part = (s, i) => (EXPRESSION_NAMES[s] || "expression " + s) + " " + i;
        text = "FAP 2: " + part(e[0], e[1]) + (e[3] > 0 ? " + " + part(e[2], e[3]) : "");
    }
    el.expression.textContent = text;
}

// ------------------------------------------------------------------- reading the drawing
const numbers = (text) => (text.match(/-?[0-9.]+(?:e-?[0-9]+)?/g) || []).map(Number);
const degrees = (rad) => rad * 180 / Math.PI;

function drawn() {
    const ft = numbers(el.features.getAttribute("transform")); // tx ty sx sy
    const roll = numbers(el.roll.getAttribute("transform"))[0];
    const jaw = numbers(el.jaw.getAttribute("transform"))[1];
    // Upper lip: M + 4 C (outer) + L + inner from the left corner: its middle ends the 2nd C.
    const u = numbers(el.lipU.getAttribute("d")), l = numbers(el.lipL.getAttribute("d"));
    const upperMid = u[2 + 24 + 2 + 6 + 5], lowerMid = l[2 + 6 + 5];
    const mouthWidth = l[24] - l[0]; // from the right corner (M) to the left one (the 4th C)
    const lidClosure = (top, bottom) => {
        const t = numbers(top.getAttribute("d")), b = numbers(bottom.getAttribute("d"));
        const d1 = (t[7] - (EYE_Y - EYE_OPEN)) / 2, d2 = ((EYE_Y + EYE_OPEN) - b[7]) / 2;
        return (d1 + d2) / EYE_OPEN;
    };
    const browRaise = (node) => {
        const p = numbers(node.getAttribute("d")); // x1 y1 cx cy x3 y3
        const mid = (p[1] + 2 * p[3] + p[5]) / 4;  // the curve at its middle
        return (BROW_Y - mid) / FAPU.ENS;
    };
    const gaze = (node) => numbers(node.getAttribute("transform")); // dx dy
    const gl = gaze(el.gazeL), gr = gaze(el.gazeR);
    const gazeDeg = (px) => degrees(Math.asin(px / EYEBALL_RADIUS));
    const cheekLift = (node) => (CHEEK_Y - Number(node.getAttribute("cy"))) / FAPU.ENS;
    const cheekPuff = (node) => (Number(node.getAttribute("rx")) - CHEEK_RX) / FAPU.ES;
    const cursor = document.querySelector("#plot .plot-cursor");
    return {
        frame : current,
        headPitchDeg : degrees(Math.asin(ft[1] / HEAD_RADIUS)),
        headYawDeg : degrees(Math.asin(ft[0] / HEAD_RADIUS)),
        headRollDeg : -roll,
        jawOpening : jaw / FAPU.MNS,
        lipGap : (lowerMid - upperMid) / FAPU.MNS,
        lipsClosed : lowerMid - upperMid < 0.05,
        mouthWidth : mouthWidth / FAPU.MW,
        // The inner lips' corners (the lower lip's path starts at the right one, its 4th C
        // ends at the left one), raised from the neutral mouth line.
        cornerLiftLeft : (MOUTH_Y - l[25]) / FAPU.MNS,
        cornerLiftRight : (MOUTH_Y - l[1]) / FAPU.MNS,
        gazeYawLeftDeg : gazeDeg(gl[0]),
        gazePitchLeftDeg : gazeDeg(gl[1]),
        gazeYawRightDeg : gazeDeg(gr[0]),
        gazePitchRightDeg : gazeDeg(gr[1]),
        cheekLiftLeft : cheekLift(el.cheekL),
        cheekLiftRight : cheekLift(el.cheekR),
        cheekPuffLeft : cheekPuff(el.cheekL),
        cheekPuffRight : cheekPuff(el.cheekR),
        expression : el.expression.textContent.trim(),
        eyelidClosureLeft : lidClosure(el.lidTL, el.lidBL),
        eyelidClosureRight : lidClosure(el.lidTR, el.lidBR),
        browRaiseLeft : browRaise(el.browL),
        browRaiseRight : browRaise(el.browR),
        mouthSource : mouthSource,
        plotCursorX : cursor ? Number(cursor.getAttribute("x1")) : null,
    };
}

// ---------------------------------------------------------------------------- the plot
const plot = document.querySelector("#plot svg");
let plotCursors = [];
let plotMap = null;
if (plot && plot.hasAttribute("data-time-start")) {
    const num = (name) => Number(plot.getAttribute(name));
    plotMap = {
        t0 : num("data-time-start"),
        t1 : num("data-time-end"),
        x0 : num("data-plot-left"),
        x1 : num("data-plot-right")
    };
    let lines = "";
    const panels = plot.querySelectorAll("g.panel");
    const spans =
        panels.length
            ? Array.from(panels, (p) => [Number(p.dataset.top), Number(p.dataset.bottom)])
            : [ [ plot.viewBox.baseVal.y, plot.viewBox.baseVal.y + plot.viewBox.baseVal.height ] ];
    for (const [top, bottom] of spans)
        lines += '<line class="plot-cursor" x1="0" x2="0" y1="' + top + '" y2="' + bottom + '"/>';
    // Parsed in the SVG element's own namespace: the page names none.
    plot.insertAdjacentHTML("beforeend", lines);
    plotCursors = Array.from(plot.querySelectorAll(".plot-cursor"));
    plot.addEventListener("click", (event) => {
        const m = plot.getScreenCTM();
        if (!m) return;
        const p = new DOMPoint(event.clientX, event.clientY).matrixTransform(m.inverse());
        const t =
            plotMap.t0 + (p.x - plotMap.x0) / (plotMap.x1 - plotMap.x0) * (plotMap.t1 - plotMap.t0);
        pause();
        seek(frameAt(t));
    });
}
function drawCursor(k) {
    if (!plotMap) return;
    const t = Math.min(Math.max(k / fps, plotMap.t0), plotMap.t1);
    const x =
        plotMap.x0 + (t - plotMap.t0) / (plotMap.t1 - plotMap.t0 || 1) * (plotMap.x1 - plotMap.x0);
    for (const line of plotCursors) {
        line.setAttribute("x1", n(x));
        line.setAttribute("x2", n(x));
    }
}

// -------------------------------------------------------------- controls and read-outs
const scrub = $("scrub"), position = $("position"), caption = $("caption"), playButton = $("play");
scrub.max = String(frames - 1);
const shown = [...tracks.keys() ].sort((a, b) => a - b);
const rows = new Map();
{
    let html = "";
    if (visemes)
        html += '<tr data-fap="1"><td>1</td><td>viseme</td><td class="value"></td><td></td></tr>';
    if (expressions)
        html +=
            '<tr data-fap="2"><td>2</td><td>expression</td><td class="value"></td><td></td></tr>';
    for (const f of shown) {
        const i = info.get(f);
        html += '<tr data-fap="' + f + '"><td>' + f + "</td><td>" + i.name +
                '</td><td class="value"></td><td>' + i.unit + "</td></tr>";
    }
    document.querySelector("#values tbody").innerHTML = html;
    for (const row of document.querySelectorAll("#values tbody tr"))
        rows.set(Number(row.dataset.fap), row);
}
$("summary").textContent =
    data.name + " \u00b7 " + data.fps + " fps \u00b7 " + data.frames + " frames (" +
    (data.frames / fps).toFixed(2) + " s) \u00b7 " + shown.length +
    (shown.length === 1 ? " FAP" : " FAPs") + (visemes ? " and visemes" : "") +
    (expressions ? " and expressions" : "") + (data.audio ? " \u00b7 with audio" : "");

function showValues(k) {
    for (const [f, row] of rows) {
        const cell = row.cells[2];
        let text = "\u2014", idle = true;
        if (f === 2) {
            const e = expressions[k];
            if (e) {
                text = EXPRESSION_NAMES[e[0]] + " " + e[1] + " / " + EXPRESSION_NAMES[e[2]] + " " +
                       e[3];
                idle = false;
            }
        } else if (f === 1) {
            const v = visemes[k];
            if (v) {
                text = visemeKeys[v[0]] + "/" + visemeKeys[v[1]] + " " + v[2];
                idle = false;
            }
        } else if (animated(f, k)) {
            const value = at(f, k);
            text = f >= 48 && f <= 50 ? value + " (" + degrees(value * AU).toFixed(2) + "\u00b0)"
                                      : String(value);
            idle = false;
        }
        cell.textContent = text;
        row.classList.toggle("idle", idle);
    }
}

function showCaption(k) {
    const marks = data.marks;
    if (!marks) return;
    const t = k / fps;
    let text = "";
    const inside = (a, b) => a <= t && t < b;
    for (const w of marks.words) {
        if (!inside(w.start, w.end)) continue;
        text = w.text + " (P " + w.pleasure + ", A " + w.arousal + ")";
        for (const s of w.syllables)
            if (inside(s.start, s.end))
                text += " \u00b7 " + s.text + (s.stressed ? " (stressed)" : "");
    }
    if (!text && marks.pauses.some((p) => inside(p[0], p[1]))) text = "(pause)";
    const v = marks.visemes.find((x) => inside(x[0], x[1]));
    if (v) text += " \u00b7 viseme " + v[2];
    caption.textContent = text || "\u00a0";
}

let current = 0, mouthSource = "none";
function draw(k) {
    current = k;
    offsets = expressionOffsets(k);
    drawHead(k);
    mouthSource = drawMouth(k);
    drawEyes(k);
    drawExpression(k);
    drawCursor(k);
    scrub.value = String(k);
    position.textContent = "frame " + k + " / " + (frames - 1) + " \u00b7 " + (k / fps).toFixed(3) +
                           " s / " + ((frames - 1) / fps).toFixed(3) + " s";
    showValues(k);
    showCaption(k);
}

// ------------------------------------------------------------------------------ clocks
// Frame k shows from k / fps seconds; the small allowance keeps k / fps itself in frame k.
const frameAt = (t) => Math.min(frames - 1, Math.max(0, Math.floor(t * fps + 1e-3)));
const audio = $("audio");
let playing = false, speed = 1, clock = "wall", wallStart = 0, wallTime = 0, request = 0;

function wallNow() { return wallTime + (performance.now() - wallStart) / 1000 * speed; }
function startWall(t) {
    clock = "wall";
    wallTime = t;
    wallStart = performance.now();
}
// The stream's time by the clock that runs: the audio's while it plays.
function time() { return clock === "audio" ? audio.currentTime : wallNow(); }

function tick() {
    request = 0;
    if (!playing) return;
    if (clock === "audio" && audio.ended) startWall(audio.currentTime); // the stream runs on
    const t = time();
    if (t * fps >= frames) {
        draw(frames - 1);
        pause();
        return;
    }
    const k = frameAt(t);
    if (k !== current) draw(k);
    request = requestAnimationFrame(tick);
}

function play() {
    if (playing) return;
    if (current >= frames - 1) draw(0);
    playing = true;
    playButton.innerHTML = "&#x275A;&#x275A;";
    const t = current / fps;
    if (audio && !(t >= audio.duration)) {
        clock = "audio";
        audio.currentTime = t;
        audio.playbackRate = speed;
        const started = audio.play();
        if (started)
            started.catch(() => {
                if (playing && clock === "audio") startWall(t);
            });
    } else {
        startWall(t);
    }
    request = requestAnimationFrame(tick);
}

function pause() {
    if (!playing) return;
    playing = false;
    if (audio) audio.pause();
    if (request) cancelAnimationFrame(request);
    request = 0;
    playButton.innerHTML = "&#x25B6;&#xFE0E;";
}

function seek(k) {
    k = Math.min(frames - 1, Math.max(0, Math.round(Number(k)) || 0));
    draw(k);
    if (audio) audio.currentTime = k / fps;
    if (playing && clock === "wall") startWall(k / fps);
}

function setSpeed(x) {
    x = Math.min(2, Math.max(0.25, Number(x) || 1));
    if (playing && clock === "wall") startWall(wallNow());
    speed = x;
    if (audio) audio.playbackRate = x;
    $("speed").value = String(x);
}

// Draws the frame the clock shows now: the audio's position when there is audio.
function sync() {
    const byAudio = audio && (!playing || clock === "audio");
    draw(frameAt(byAudio ? audio.currentTime : time()));
    return current;
}

if (audio) {
    // Moving the paused audio (its own controls, a script) moves the face with it.
    audio.addEventListener("seeked", () => {
        if (!playing) sync();
    });
    audio.addEventListener("ended", () => {
        if (playing) startWall(audio.currentTime);
    });
}

$("play").addEventListener("click", () => (playing ? pause() : play()));
$("first").addEventListener("click", () => {
    pause();
    seek(0);
});
$("last").addEventListener("click", () => {
    pause();
    seek(frames - 1);
});
$("prev").addEventListener("click", () => {
    pause();
    seek(current - 1);
});
$("next").addEventListener("click", () => {
    pause();
    seek(current + 1);
});
$("speed").addEventListener("change", (e) => setSpeed(e.target.value));
scrub.addEventListener("input", () => {
    pause();
    seek(Number(scrub.value));
});
document.addEventListener("keydown", (e) => {
    if (e.target && (e.target.tagName === "SELECT" || e.target.tagName === "INPUT")) return;
    const keys = {
        ArrowLeft : () => {
            pause();
            seek(current - 1);
        },
        ArrowRight : () => {
            pause();
            seek(current + 1);
        },
        Home : () => {
            pause();
            seek(0);
        },
        End : () => {
            pause();
            seek(frames - 1);
        },
        " " : () => (playing ? pause() : play())
    };
    if (keys[e.key]) {
        keys[e.key]();
        e.preventDefault();
    }
});

draw(0);
const audioReady = !audio || audio.readyState >= 1 ? Promise.resolve() : new Promise((resolve) => {
    audio.addEventListener("loadedmetadata", () => resolve(), {once : true});
    audio.addEventListener("error", () => {
        console.error("fapgen preview: the embedded audio cannot be played");
        resolve();
    }, {once : true});
});

window.fapgen = {
    ready : audioReady.then(() => {
        window.fapgen.isReady = true;
        return true;
    }),
    isReady : false,
    seek : (k) => {
        seek(k);
        return current;
    },
    frame : () => current,
    frameCount : () => frames,
    fps : () => fps,
    time : () => current / fps,
    frameAt : frameAt,
    drawn : drawn,
    play : play,
    pause : pause,
    playing : () => playing,
    speed : () => speed,
    setSpeed : setSpeed,
    sync : sync,
    audio : () => audio || null,
    clock : () => (playing ? clock : "paused"),
};
})();
