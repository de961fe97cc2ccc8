// The report page's inline style sheet and script (report.cpp embeds them; no external file).
// The script's ids and data attributes are documented in report.h.
#pragma once

namespace ff {

inline constexpr const char* kReportStyle = R"CSS(
:root{--fg:#1f2328;--muted:#656d76;--line:#d0d7de;--bg:#fff;--soft:#f6f8fa;
--pass:#1a7f37;--fail:#cf222e;--kd:#9a6700;--up:#8250df;--crash:#82071e;--timeout:#bc4c00;--unsup:#6e7781;--bad:#bf3989;--qw:#7d8b00}
*{box-sizing:border-box}
body{margin:0;font:13px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;color:var(--fg);background:var(--bg)}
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
.card{border:1px solid var(--line);border-left:5px solid var(--unsup);background:var(--soft);border-radius:6px;padding:6px 12px;min-width:104px;text-align:left;cursor:pointer;font:inherit;color:inherit}
.card .n{display:block;font-size:22px;font-weight:600;line-height:1.1}.card .l{font-size:11px;color:var(--muted)}
.card.zero{opacity:.45}.card.total{border-left-color:#24292f}
.card.v-pass{border-left-color:var(--pass)}.card.v-fail{border-left-color:var(--fail)}.card.v-known-deviation{border-left-color:var(--kd)}
.card.v-unexpected-pass{border-left-color:var(--up)}.card.v-crash{border-left-color:var(--crash)}.card.v-timeout{border-left-color:var(--timeout)}
.card.v-bad-output{border-left-color:var(--bad)}.card.v-quality-warning{border-left-color:var(--qw)}
.breakdowns{display:flex;gap:32px;flex-wrap:wrap;margin-top:10px}
table{border-collapse:collapse}
table.grid th,table.grid td{border-bottom:1px solid var(--line);padding:3px 8px;text-align:left;vertical-align:top}
table.grid thead th{background:var(--soft);font-weight:600;white-space:nowrap}
table.grid td.zero{color:#afb8c1}
th.v-pass{color:var(--pass)}th.v-fail{color:var(--fail)}th.v-known-deviation{color:var(--kd)}th.v-crash{color:var(--crash)}
th.v-unexpected-pass{color:var(--up)}th.v-timeout{color:var(--timeout)}th.v-bad-output{color:var(--bad)}th.v-quality-warning{color:var(--qw)}
.env{display:flex;gap:24px;flex-wrap:wrap;align-items:flex-start}
table.kv caption{text-align:left;font-weight:600;padding:2px 0}
table.kv th{text-align:left;color:var(--muted);font-weight:normal;padding:1px 12px 1px 0;white-space:nowrap;vertical-align:top}
table.kv td{padding:1px 0;font-family:ui-monospace,"DejaVu Sans Mono",monospace;font-size:12px}
.filters{display:flex;gap:14px;align-items:center;margin:4px 0 8px;flex-wrap:wrap}
.filters select,.filters input{font:inherit;padding:2px 4px;border:1px solid var(--line);border-radius:4px}
.scroll{overflow-x:auto}
table.cases{width:100%}
table.cases td.msg{color:var(--muted);max-width:520px}
.num{text-align:right;white-space:nowrap}.bad{color:var(--fail)}.ok{color:var(--pass)}
th.sortable{cursor:pointer;user-select:none}th.sortable:hover{text-decoration:underline}
a.goto{color:#0969da;cursor:pointer;text-decoration:none}a.goto:hover{text-decoration:underline}
.badge{display:inline-block;padding:0 7px;border-radius:10px;font-size:11px;font-weight:600;color:#fff;background:var(--unsup);white-space:nowrap}
.badge.v-pass{background:var(--pass)}.badge.v-fail{background:var(--fail)}.badge.v-known-deviation{background:var(--kd)}
.badge.v-unexpected-pass{background:var(--up)}.badge.v-crash{background:var(--crash)}.badge.v-timeout{background:var(--timeout)}
.badge.v-bad-output{background:var(--bad)}.badge.v-quality-warning{background:var(--qw)}
.tag{display:inline-block;background:#ddf4ff;color:#0550ae;border-radius:10px;padding:0 6px;margin:0 3px 1px 0;font-size:11px}
details.case-detail{border:1px solid var(--line);border-radius:6px;margin:8px 0;background:#fff}
details.case-detail>summary{padding:6px 10px;cursor:pointer;background:var(--soft);border-radius:6px}
details.case-detail[open]>summary{border-bottom:1px solid var(--line);border-radius:6px 6px 0 0}
details.case-detail .body{padding:6px 12px 12px}
p.message{margin:6px 0;font-weight:500}
.box{border-radius:6px;padding:6px 10px;margin:6px 0}
.box.kd{background:#fff8c5;border:1px solid #d4a72c}
.box.crash{background:#ffebe9;border:1px solid #ff8182}
pre.stderr{margin:4px 0 0;background:#fff;border:1px solid #ffcecb;padding:6px;max-height:220px;overflow:auto;white-space:pre-wrap}
.images{display:flex;gap:16px;flex-wrap:wrap;align-items:flex-start;margin:8px 0}
figure{margin:0}
figure img{display:block;image-rendering:pixelated;image-rendering:crisp-edges;border:1px solid var(--line);
background:repeating-conic-gradient(#2b2b2b 0% 25%,#383838 0% 50%) 0 0/16px 16px}
figure img[data-broken]{outline:3px solid var(--fail)}
figcaption{font-size:12px;margin-top:2px}
.image-missing{width:256px;height:256px;display:flex;flex-direction:column;align-items:center;justify-content:center;
border:1px dashed var(--fail);color:var(--fail);background:var(--soft);text-align:center;word-break:break-all;padding:8px}
.scale{width:256px;margin-top:4px}.magma-bar{height:10px;border:1px solid var(--line)}
.scale .ticks{display:flex;justify-content:space-between;font-size:11px}
ul.legend{list-style:none;padding:0;margin:4px 0 0;display:flex;gap:10px;flex-wrap:wrap;font-size:11px}
ul.legend i{display:inline-block;width:10px;height:10px;margin-right:3px;border:1px solid #8c959f;vertical-align:-1px}
.cols{display:flex;gap:24px;flex-wrap:wrap}.cols>div{flex:1 1 420px;min-width:0}
p.bounds{margin:4px 0;font-size:12px}
pre.src{background:var(--soft);border:1px solid var(--line);border-radius:6px;padding:6px 0;max-height:360px;overflow:auto;margin:0}
pre.src .ln{display:inline-block;width:3.5em;padding-right:10px;text-align:right;color:#8c959f;user-select:none}
pre.src .dir{color:#8250df}
table.vertices tr.bad td{background:#fff5f5}
.plot svg{max-width:100%;height:auto}
#focus-note{display:none}
body[data-focus] #focus-note{display:block;margin:8px 0}
body[data-focus] main>section:not(#details),body[data-focus] details.case-detail:not(.focused){display:none}
[hidden]{display:none!important}
)CSS";

inline constexpr const char* kReportScript = R"JS(
(function () {
  'use strict';
  const $ = (s) => document.querySelector(s);
  const $$ = (s) => Array.from(document.querySelectorAll(s));

  // Images: data-decoded="1" once decoded with pixels, data-broken="1" otherwise.
  function mark(img) {
    if (img.naturalWidth > 0) { img.dataset.decoded = '1'; delete img.dataset.broken; }
    else img.dataset.broken = '1';
  }
  $$('img.case-img').forEach((img) => {
    img.addEventListener('load', () => mark(img));
    img.addEventListener('error', () => { img.dataset.broken = '1'; });
    if (img.complete) mark(img);
  });

  // Filters, kept in the URL hash: #verdict=FAIL&folder=clip&tag=spot&text=cone&sort=margin
  const F = { verdict: $('#filter-verdict'), folder: $('#filter-folder'), tag: $('#filter-tag'), text: $('#filter-text') };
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
  function matches(el) {
    const d = el.dataset, v = F.verdict.value, f = F.folder.value, t = F.tag.value, q = F.text.value.toLowerCase();
    if (v === 'failures' ? d.failure !== '1' : v && d.verdict !== v) return false;
    if (f && d.folder !== f) return false;
    if (t && !(' ' + d.tags + ' ').includes(' ' + t + ' ')) return false;
    if (q && !d.case.toLowerCase().includes(q)) return false;
    return true;
  }
  function cmp(x, y) { return x < y ? -1 : x > y ? 1 : 0; }
  function order() {
    const tb = $('#cases tbody');
    const rows = $$('#cases tbody tr.case-row');
    const key = (r) => parseFloat(r.dataset.margin);
    rows.sort((a, b) => sort === 'margin' ? cmp(key(a), key(b)) || cmp(+a.dataset.index, +b.dataset.index)
                      : sort === '-margin' ? cmp(key(b), key(a)) || cmp(+a.dataset.index, +b.dataset.index)
                      : cmp(+a.dataset.index, +b.dataset.index));
    rows.forEach((r) => tb.appendChild(r));
    $('#sort-margin').dataset.sort = sort;
  }
  function apply() {
    let n = 0;
    $$('tr.case-row').forEach((r) => { const ok = matches(r); r.hidden = !ok; n += ok ? 1 : 0; });
    $$('details.case-detail').forEach((d) => { d.hidden = !matches(d); });
    $('#count-visible').textContent = String(n);
    order();
  }
  for (const k in F) F[k].addEventListener(k === 'text' ? 'input' : 'change', () => { apply(); writeHash(); });
  $('#sort-margin').addEventListener('click', () => { sort = sort === 'margin' ? '-margin' : 'margin'; apply(); writeHash(); });
  $$('.card').forEach((c) => c.addEventListener('click', () => { F.verdict.value = c.dataset.verdict; apply(); writeHash(); }));
  $$('a.goto').forEach((a) => a.addEventListener('click', () => {
    const d = document.getElementById(a.dataset.target);
    if (d) { d.hidden = false; d.open = true; d.scrollIntoView({ block: 'start' }); }
  }));
  // #focus=case-N shows that case alone, open (a permalink for CI; the docs' screenshot).
  function focus() {
    const id = new URLSearchParams(location.hash.slice(1)).get('focus');
    const d = id && document.getElementById(id);
    $$('details.case-detail.focused').forEach((e) => e.classList.remove('focused'));
    if (d) { d.hidden = false; d.open = true; d.classList.add('focused'); document.body.dataset.focus = id; }
    else delete document.body.dataset.focus;
  }
  $('#focus-all').addEventListener('click', () => { location.hash = ''; });
  window.addEventListener('hashchange', () => { readHash(); apply(); focus(); });
  readHash();
  apply();
  focus();
  document.body.dataset.ready = '1';
})();
)JS";

}  // namespace ff
