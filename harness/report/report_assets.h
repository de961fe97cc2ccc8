// The report page's inline style sheet and script (report.cpp embeds them; no external file).
// The script's ids and data attributes are documented in report.h.
#pragma once

namespace ff {

inline constexpr const char* kReportStyle = R"CSS(
:root{--fg:#1f2328;--muted:#656d76;--line:#d0d7de;--bg:#fff;--soft:#f6f8fa;
--pass:#1a7f37;--fail:#cf222e;--kd:#9a6700;--up:#8250df;--crash:#82071e;--timeout:#bc4c00;--unsup:#6e7781;--bad:#bf3989;--qw:#7d8b00}
*{box-sizing:border-box}
body{margin:0;font:13px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;color:var(--fg);
background:var(--bg)}
header.top{padding:12px 24px;background:#24292f;color:#fff;display:flex;align-items:baseline;gap:24px;flex-wrap:wrap}
header.top h1{font-size:18px;margin:0;font-weight:600}
header.top .sub{display:flex;gap:16px;color:#c9d1d9;flex-wrap:wrap}
header.top code{color:#c9d1d9;background:#32383f;padding:1px 6px;border-radius:4px}
main{padding:12px 24px 48px}
h2{font-size:15px;margin:18px 0 8px;padding-bottom:4px;border-bottom:1px solid var(--line)}
h3{font-size:13px;margin:0 0 4px}h4{font-size:13px;margin:12px 0 4px}
.muted{color:var(--muted);font-weight:normal}
code,pre,.num{font-family:ui-monospace,"DejaVu Sans Mono",Menlo,monospace;font-size:12px}
.cards{display:flex;gap:8px;flex-wrap:wrap}
.card{border:1px solid var(--line);border-left:5px solid var(--unsup);background:var(--soft);border-radius:6px;
padding:6px 12px;min-width:104px;text-align:left;cursor:pointer;font:inherit;color:inherit}
.card .n{display:block;font-size:22px;font-weight:600;line-height:1.1}.card .l{font-size:11px;color:var(--muted)}
.card.zero{opacity:.45}.card.total{border-left-color:#24292f}
.card.v-pass{border-left-color:var(--pass)}.card.v-fail{border-left-color:var(--fail)}
.card.v-known-deviation{border-left-color:var(--kd)}
.card.v-unexpected-pass{border-left-color:var(--up)}.card.v-crash{border-left-color:var(--crash)}.card.v-resource-limit{border-left-color:var(--crash)}
.card.v-timeout{border-left-color:var(--timeout)}
.card.v-bad-output{border-left-color:var(--bad)}.card.v-quality-warning{border-left-color:var(--qw)}
.breakdowns{display:flex;gap:32px;flex-wrap:wrap;margin-top:10px}
table{border-collapse:collapse}
table.grid th,table.grid td{border-bottom:1px solid var(--line);padding:3px 8px;text-align:left;vertical-align:top}
table.grid thead th{background:var(--soft);font-weight:600;white-space:nowrap}
table.grid td.zero{color:#afb8c1}
th.v-pass{color:var(--pass)}th.v-fail{color:var(--fail)}th.v-known-deviation{color:var(--kd)}
th.v-crash{color:var(--crash)}th.v-resource-limit{color:var(--crash)}
th.v-unexpected-pass{color:var(--up)}th.v-timeout{color:var(--timeout)}th.v-bad-output{color:var(--bad)}th.v-quality-warning{color:var(--qw)}
.env{display:flex;gap:24px;flex-wrap:wrap;align-items:flex-start}
table.kv caption{text-align:left;font-weight:600;padding:2px 0}
table.kv th{text-align:left;color:var(--muted);font-weight:normal;padding:1px 12px 1px 0;white-space:nowrap;
vertical-align:top}
table.kv td{padding:1px 0;font-family:ui-monospace,"DejaVu Sans Mono",monospace;font-size:12px}
.filters{display:flex;gap:14px;align-items:center;margin:4px 0 8px;flex-wrap:wrap}
.filters select,.filters input{font:inherit;padding:2px 4px;border:1px solid var(--line);border-radius:4px}
.scroll{overflow-x:auto}
table.cases{width:100%}
table.cases td.msg{color:var(--muted);max-width:520px}
.num{text-align:right;white-space:nowrap}.bad{color:var(--fail)}.ok{color:var(--pass)}
th.sortable{cursor:pointer;user-select:none}th.sortable:hover{text-decoration:underline}
a.goto{color:#0969da;cursor:pointer;text-decoration:none}a.goto:hover{text-decoration:underline}
.badge{display:inline-block;padding:0 7px;border-radius:10px;font-size:11px;font-weight:600;color:#fff;
background:var(--unsup);white-space:nowrap}
.badge.v-pass{background:var(--pass)}.badge.v-fail{background:var(--fail)}.badge.v-known-deviation{background:var(--kd)}
.badge.v-unexpected-pass{background:var(--up)}.badge.v-crash{background:var(--crash)}.badge.v-resource-limit{background:var(--crash)}
.badge.v-timeout{background:var(--timeout)}
.badge.v-bad-output{background:var(--bad)}
.tag{display:inline-block;background:#ddf4ff;color:#0550ae;border-radius:10px;padding:0 6px;margin:0 3px 1px 0;
font-size:11px}
details.case-detail{border:1px solid var(--line);border-radius:6px;margin:8px 0;background:#fff}
details.case-detail>summary{padding:6px 10px;cursor:pointer;background:var(--soft);border-radius:6px}
details.case-detail[open]>summary{border-bottom:1px solid var(--line);border-radius:6px 6px 0 0}
details.case-detail .body{padding:6px 12px 12px}
p.message{margin:6px 0;font-weight:500}
.box{border-radius:6px;padding:6px 10px;margin:6px 0}
.box.kd{background:#fff8c5;border:1px solid #d4a72c}
.box.crash{background:#ffebe9;border:1px solid #ff8182}
pre.stderr{margin:4px 0 0;background:#fff;border:1px solid #ffcecb;padding:6px;max-height:220px;overflow:auto;
white-space:pre-wrap}
.images{display:flex;gap:16px;flex-wrap:wrap;align-items:flex-start;margin:8px 0}
figure{margin:0}
figure img{display:block;image-rendering:pixelated;image-rendering:crisp-edges;border:1px solid var(--line);
background:repeating-conic-gradient(#2b2b2b 0% 25%,#383838 0% 50%) 0 0/16px 16px}
figure img[data-broken]{outline:3px solid var(--fail)}
figcaption{font-size:12px;margin-top:2px}
.image-missing{width:256px;height:256px;display:flex;flex-direction:column;align-items:center;justify-content:center;
border:1px dashed var(--fail);color:var(--fail);background:var(--soft);text-align:center;word-break:break-all;
padding:8px}
.scale{width:256px;margin-top:4px}.magma-bar{height:10px;border:1px solid var(--line)}
.scale .ticks{display:flex;justify-content:space-between;font-size:11px}
ul.legend{list-style:none;padding:0;margin:4px 0 0;display:flex;gap:10px;flex-wrap:wrap;font-size:11px}
ul.legend i{display:inline-block;width:10px;height:10px;margin-right:3px;border:1px solid #8c959f;vertical-align:-1px}
.cols{display:flex;gap:24px;flex-wrap:wrap}.cols>div{flex:1 1 420px;min-width:0}
p.bounds{margin:4px 0;font-size:12px}
pre.src{background:var(--soft);border:1px solid var(--line);border-radius:6px;padding:6px 0;max-height:360px;
overflow:auto;margin:0}
pre.src .ln{display:inline-block;width:3.5em;padding-right:10px;text-align:right;color:#8c959f;user-select:none}
pre.src .dir{color:#8250df}
table.vertices tr.bad td{background:#fff5f5}
.plot svg{max-width:100%;height:auto}
#focus-note{display:none}
body[data-focus] #focus-note{display:block;margin:8px 0}
body[data-focus] main>:not(#details),body[data-focus] details.case-detail:not(.focused){display:none}
#overview .cards{margin:4px 0 8px}
table.cases td.msg{max-width:640px}
tr.empty-note td{color:var(--muted);font-style:italic;padding:10px 8px}
details#rest>summary{cursor:pointer;margin:18px 0 8px}details#rest>summary h2{display:inline;border:0}
table.env th{color:var(--muted);font-weight:normal;white-space:nowrap}table.env td{font-family:ui-monospace,monospace;
font-size:12px}
table.env tr.sub th{color:var(--fg);font-weight:600;background:var(--soft)}
td.files{font-family:ui-monospace,monospace;font-size:12px;white-space:pre}
code.rerun{display:inline-block;background:var(--soft);border:1px solid var(--line);border-radius:4px;padding:2px 6px;
user-select:all}
tr.change.c-regression td:first-child{color:var(--fail);font-weight:600}
tr.change.c-fix td:first-child{color:var(--pass);font-weight:600}
.plot img{max-width:100%;height:auto}
[hidden]{display:none!important}
)CSS";

inline constexpr const char* kReportScript = R"JS(
(function () {
  'use strict';
  const t0 = performance.now();
  const $ = (s) => document.querySelector(s);
  const $$ = (s) => Array.from(document.querySelectorAll(s));
  const DATA = JSON.parse($('#report-data').textContent);
  // What the search box looks in: name, title, message, deviation reason.
  const SEARCH = DATA.cases.map((c) => [c.n, c.t, c.m, c.dev ? c.dev.reason : ''].join(' ').toLowerCase());
  const NUM = (v) => v === 'inf' ? Infinity : v === '-inf' ? -Infinity : v === 'nan' ? NaN : v;
  function fmt(v, d) {
    v = NUM(v);
    if (Number.isNaN(v)) return 'NaN';
    if (!Number.isFinite(v)) return v > 0 ? '\u221e' : '\u2212\u221e';
    return String(+v.toPrecision(d || 6));
  }
  // Elements from data, text always through textContent (never markup).
  function el(tag, attrs, ...kids) {
    const e = document.createElement(tag);
    for (const k in attrs || {}) {
      if (k === 'class') e.className = attrs[k];
      else if (k === 'text') e.textContent = attrs[k];
      else e.setAttribute(k, attrs[k]);
    }
    for (const k of kids) if (k !== null && k !== undefined) e.append(k);
    return e;
  }
  function table(cls, head, rows) {
    return el('table', { class: 'grid ' + cls }, el('thead', {}, el('tr', {}, ...head.map((h) => el('th',
        { text: h })))),
      el('tbody', {}, ...rows));
  }
  function mark(img) {
    if (img.naturalWidth > 0) { img.dataset.decoded = '1'; delete img.dataset.broken; } else img.dataset.broken = '1';
  }
  const LEGEND = [['#00aa00', 'correct'], ['#e60000', 'extra'], ['#9600c8', 'missing'], ['#f0dc00', 'MAY'],
    ['#0096e6', 'moved by one unit (\u00a73.4.1 rule 1)'], ['#000', 'empty']];
  const EXCESS = [['#fff', 'beyond the bound'], ['#404040', 'within, not exact'], ['#000', 'equal'], ['#f0f', 'NaN']];
  function legend(items) {
    return el('ul', { class: 'legend' }, ...items.map(([c,
        l]) => { const i = el('i'); i.style.background = c; return el('li', {}, i, l); }));
  }
  function figure(c, im) {
    const f = el('figure');
    if (!im.uri) {
      f.append(el('div', { class: 'image-missing' }, 'image missing', el('br'), el('small', { text: im.missing })),
        el('figcaption', { text: im.cap }));
      return f;
    }
    const img = el('img', { class: 'case-img', alt: im.cap, width: im.w * im.z, height: im.h * im.z });
    img.addEventListener('load', () => mark(img));
    img.addEventListener('error', () => { img.dataset.broken = '1'; });
    img.src = im.uri;
    f.append(img, el('figcaption', {}, im.cap + ' ', el('span', { class: 'muted',
        text: im.w + '\u00d7' + im.h + ' \u00d7' + im.z })));
    if (im.kind === 'diff') {
      const s = +fmt(c.scale, 4);
      f.append(el('div', { class: 'scale' }, el('div', { class: 'magma-bar' }),
        el('div', { class: 'ticks' }, el('span', { text: '0' }), el('span', { text: 'bound ' + s + '/255' }),
          el('span', { text: '\u2265' + +(2 * s).toPrecision(4) + ' (beyond)' })),
        el('div', { class: 'muted', text: 'max over RGBA, against the case\'s bound' })));
    }
    if (im.kind === 'excess') f.append(legend(EXCESS));
    if (im.kind === 'mask') f.append(legend(LEGEND));
    return f;
  }
  // POSIX sh quoting: a word of safe characters as it is, anything else in single quotes.
  const sh = (w) => /^[A-Za-z0-9_.\/:+,=-]+$/.test(w) ? w : "'" + w.replace(/'/g, "'\\''") + "'";
  const fileOf = (c) => c.f || 'cases/' + c.n + '.case';  // the catalogue path, left out of the data
  const rerun = (c) => 'ffconform run ' + sh(fileOf(c)) + ' --backend ' + sh(c.b) + ' --out out/rerun';
  function panel(i) {
    const c = DATA.cases[i];
    const body = el('div', { class: 'body' });
    if (c.m) body.append(el('p', { class: 'message', text: c.m }));
    body.append(el('p', {}, 'rerun: ', el('code', { class: 'rerun', text: rerun(c) })));
    if (c.dev) {
      body.append(el('div', { class: 'box kd' }, el('b', { text: 'Known deviation' }), ' \u2014 spec ',
        el('span', { class: 'section', text: c.dev.section }), el('br'), el('span', { class: 'reason',
            text: c.dev.reason }),
        ' ', el('span', { class: 'muted', text: '(listed at ' + c.dev.file + ':' + c.dev.line + ')' })));
    }
    if (c.sig || c.err || ['CRASH', 'TIMEOUT', 'BAD-OUTPUT'].includes(c.v)) {
      body.append(el('div', { class: 'box crash' },
        el('b',
            { text: c.sig ? 'Worker ended by signal ' + c.sig
              : c.v === 'TIMEOUT' ? 'Worker exceeded its time limit' : 'Worker output' }),
        el('div', { class: 'muted', text: 'worker\'s last output:' }), el('pre', { class: 'stderr',
            text: c.err || '(none)' })));
    }
    if (c.imgs) body.append(el('div', { class: 'images' }, ...c.imgs.map((im) => figure(c, im))));
    const left = el('div'), right = el('div');
    left.append(el('h4', { text: 'Comparison' }));
    if (!c.layers.length) left.append(el('p', { class: 'muted', text: 'no comparison ran' }));
    else {
      left.append(table('layers', ['layer', 'result', 'failures', 'worst margin', 'summary'], c.layers.map((l) =>
        el('tr', {}, el('th', { text: l[0] }), el('td', { class: l[1] ? 'ok' : 'bad', text: l[1] ? 'pass' : 'FAIL' }),
          el('td', { class: 'num', text: l[2] }), el('td', { class: 'num', text: fmt(l[3], 4) }), el('td',
              { text: l[4] })))));
      const b = c.bounds;
      left.append(el('p', { class: 'bounds' },
          'bounds: colour ' + fmt(b[0]) + ', position ' + fmt(b[1]) + ' px, depth ' +
        fmt(b[2]) + ', pixel colour ' + fmt(b[3]), el('br'), el('span', { class: 'muted', text: DATA.strings[b[4]] })));
    }
    if (c.notes) left.append(el('ul', { class: 'notes' }, ...c.notes.map((n) => el('li', { text: n }))));
    if (c.stats) {
      const s = c.stats;
      left.append(el('h4', { text: 'Image statistics' }), el('table', { class: 'kv stats' }, el('tbody', {},
        ...[['max error', fmt(s[0], 4) + ' /255 at (' + s[1] + ', ' + s[2] + ')'], ['mean / RMS', fmt(s[3],
            4) + ' / ' + fmt(s[4], 4) + ' /255'],
          ['PSNR', fmt(s[5], 4) + ' dB'], ['failing pixels', s[6]], ['NaN pixels', s[7]]].map(([k, v]) =>
          el('tr', {}, el('th', { text: k }), el('td', { text: v }))))));
    }
    if (c.rows) {
      left.append(el('h4', {}, 'Vertices ', el('span', { class: 'muted',
          text: '(failing rows first; ' + c.rows.length + ' of ' + c.nrows + ' values)' })),
        el('div', { class: 'scroll' }, table('vertices', ['prim', 'vert', 'field', 'reference', 'actual',
            'difference', 'bound', 'margin'],
          c.rows.map((r) => el('tr', { class: r[8] ? 'ok' : 'bad' }, el('td', { text: r[0] }), el('td',
              { text: r[1] }), el('td', { text: r[2] }),
            ...[[r[3], 9], [r[4], 9], [r[5], 4], [r[6], 4], [r[7], 4]].map(([v, d]) => el('td', { class: 'num',
                text: fmt(v, d) })))))));
    }
    right.append(el('h4', {}, 'Case text ', el('span', { class: 'muted', text: fileOf(c) })));
    const t = DATA.texts[fileOf(c)];
    if (!t) right.append(el('p', { class: 'muted', text: 'case file not found' }));
    else {
      const pre = el('pre', { class: 'src' });
      t[0].split('\n').slice(0, -1).forEach((line, k) => {
        pre.append(el('span', { class: 'ln', text: String(k + 1) }),
          el('span', /^\s*@/.test(line) ? { class: 'dir', text: line } : { text: line }), '\n');
      });
      right.append(pre);
      if (t[1]) right.append(el('p', { class: 'muted', text: t[1] + ' more line(s) in ' + fileOf(c) }));
    }
    body.append(el('div', { class: 'cols' }, left, right));
    const d = el('details', { class: 'case-detail', id: 'case-' + i, 'data-verdict': c.v, 'data-case': c.n,
        'data-backend': c.b },
      el('summary', {}, el('span', { class: 'badge v-' + c.v.toLowerCase(), text: c.v }), ' ', el('b', { text: c.n }),
        ' [' + c.b + '] ', el('span', { class: 'muted', text: c.t })), body);
    return d;
  }
  const shown = new Map();  // index -> panel element
  function ensure(i) {
    if (!shown.has(i)) {
      const d = panel(i);
      shown.set(i, d);
      // Panels in table order: before the first one with a later row.
      const rows = $$('tr.case-row').map((r) => +r.dataset.index);
      const pos = rows.indexOf(i);
      const after = Array.from(shown.values()).find((e) => rows.indexOf(+e.id.slice(5)) > pos);
      $('#panels').insertBefore(d, after || null);
    }
    return shown.get(i);
  }

  // Filters, kept in the URL hash: #verdict=FAIL&backend=egl&folder=clip&tag=spot&text=cone&sort=margin
  const F = { verdict: $('#filter-verdict'), backend: $('#filter-backend'), folder: $('#filter-folder'),
    tag: $('#filter-tag'), text: $('#filter-text') };
  let sort = '';
  function readHash() {
    const p = new URLSearchParams(location.hash.slice(1));
    for (const k in F) F[k].value = p.get(k) || '';
    sort = p.get('sort') || '';
  }
  function writeHash() {
    const p = new URLSearchParams();
    for (const k in F) if (F[k].value) p.set(k, F[k].value);
    if (sort) p.set('sort', sort);
    const h = p.toString();
    try { history.replaceState(null, '', h ? '#' + h : location.pathname + location.search); } catch (e) { /* file: */ }
  }
  function matches(d) {
    const v = F.verdict.value, q = F.text.value.toLowerCase();
    const rest = d.verdict === 'PASS' || d.verdict === 'UNSUPPORTED';
    if (v === 'failures' ? d.failure !== '1' : v === 'problems' ? rest : v && d.verdict !== v) return false;
    if (F.backend.value && d.backend !== F.backend.value) return false;
    if (F.folder.value && d.folder !== F.folder.value) return false;
    if (F.tag.value && !(' ' + d.tags + ' ').includes(' ' + F.tag.value + ' ')) return false;
    if (q && !SEARCH[+d.index].includes(q)) return false;
    return true;
  }
  const cmp = (x, y) => x < y ? -1 : x > y ? 1 : 0;
  function key(r) { return sort.endsWith('margin') ? parseFloat(r.dataset.margin) : -parseFloat(r.dataset.badness); }
  function order(tb) {
    const rows = Array.from(tb.querySelectorAll('tr.case-row'));
    const sev = (a, b) => cmp(+a.dataset.rank, +b.dataset.rank) || cmp(-parseFloat(a.dataset.badness),
        -parseFloat(b.dataset.badness));
    const base = (a, b) => sev(a, b) || cmp(+a.dataset.pos, +b.dataset.pos);
    rows.sort((a, b) => sort === 'margin' ? cmp(key(a), key(b)) || base(a, b)
      : sort === '-margin' ? cmp(key(b), key(a)) || base(a, b)
        : sort === 'badness' ? cmp(key(a), key(b)) || base(a, b) : base(a, b));
    const note = tb.querySelector('.empty-note');
    rows.forEach((r) => tb.insertBefore(r, note));
  }
  $$('tr.case-row').forEach((r, k) => { r.dataset.pos = String(k); });
  function apply() {
    let n = 0, problems = 0;
    $$('tr.case-row').forEach((r) => {
      const ok = matches(r.dataset);
      r.hidden = !ok;
      n += ok ? 1 : 0;
      if (ok && r.closest('#problems')) problems += 1;
      const d = shown.get(+r.dataset.index);
      if (d) d.hidden = !ok;
    });
    $('#problems-empty').hidden = problems > 0;
    $('#count-visible').textContent = String(n);
    $$('table.cases tbody').forEach(order);
    $$('th.sortable').forEach((th) => { th.dataset.active = sort.replace('-', '') === th.dataset.sort ? sort : ''; });
  }
  for (const k in F) F[k].addEventListener(k === 'text' ? 'input' : 'change', () => { apply(); writeHash(); });
  $$('th.sortable').forEach((th) => th.addEventListener('click', () => {
    sort = th.dataset.sort === 'margin' ? (sort === 'margin' ? '-margin' : 'margin')
      : (sort === 'badness' ? '' : 'badness');
    apply(); writeHash();
  }));
  $$('.card').forEach((c) => c.addEventListener('click',
      () => { F.verdict.value = c.dataset.verdict; apply(); writeHash(); }));
  document.addEventListener('click', (ev) => {
    const a = ev.target.closest && ev.target.closest('a.goto[data-target]');
    if (!a) return;
    const d = ensure(+a.dataset.target.slice(5));
    d.hidden = false; d.open = true; d.scrollIntoView({ block: 'start' });
  });
  // #focus=case-N shows that case alone, open (a permalink for CI; the docs' screenshot).
  function focus() {
    const id = new URLSearchParams(location.hash.slice(1)).get('focus');
    $$('details.case-detail.focused').forEach((e) => e.classList.remove('focused'));
    const i = id && /^case-\d+$/.test(id) ? +id.slice(5) : -1;
    if (i >= 0 && i < DATA.cases.length) {
      const d = ensure(i);
      d.hidden = false; d.open = true; d.classList.add('focused'); document.body.dataset.focus = id;
    } else delete document.body.dataset.focus;
  }
  $('#focus-all').addEventListener('click', () => { location.hash = ''; });
  window.addEventListener('hashchange', () => { readHash(); apply(); focus(); });
  // Non-PASS panels now, open; PASS panels when asked for.
  $$('#problems tr.case-row').forEach((r) => { ensure(+r.dataset.index).open = true; });
  readHash();
  apply();
  focus();
  // Time to interactive: the script's own run, and everything since navigation started (parsing included).
  document.body.dataset.readyMs = String(Math.round(performance.now() - t0));
  document.body.dataset.interactiveMs = String(Math.round(performance.now()));
  document.body.dataset.ready = '1';
})();
)JS";

}  // namespace ff
