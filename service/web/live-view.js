// The live view: polls GET /api/state once a second (service/README.md,
// "Live view") and draws each radar's estimates with their 1-sigma bands on
// <canvas>. Plain JavaScript, nothing fetched but /api/state: the centre may
// have no internet.
'use strict';

const POLL_MS = 1000;

// The components as radbias-echo prints them: name, unit, scale from the
// JSON's SI value, decimals.
const COMPONENTS = [
  {key: 'range_offset_m', label: 'range offset drb', unit: 'm', scale: 1, digits: 1},
  {key: 'range_gain', label: 'range gain drg', unit: '%', scale: 100, digits: 4},
  {key: 'azimuth_offset_rad', label: 'azimuth offset da', unit: 'mrad', scale: 1e3, digits: 3},
  {key: 'elevation_offset_rad', label: 'elevation offset de', unit: 'mrad', scale: 1e3, digits: 3},
  {key: 'time_offset_s', label: 'time offset dt', unit: 'ms', scale: 1e3, digits: 1},
];

const STATUS_COLOURS = {
  VALID: '#2e7d32',
  CONVERGING: '#ef8f00',
  UNOBSERVABLE: '#c62828',
  STALE: '#78808c',
};
const NO_STATUS_COLOUR = '#9aa3ad';
const BAND_COLOUR = 'rgba(33, 110, 200, 0.20)';

// Each radar's points, oldest first, as merged from the answers; the index
// of the newest point seen (the next request's ?since=).
const history = new Map();
let lastIndex = 0;
let historyPoints = 720;
const panels = new Map();

// A number as C's printf("%.Nf"): toFixed rounds the exact binary value as
// glibc does, so the page shows the digits radbias-echo would.
function fixed(value, digits) {
  return Number.isFinite(value) ? value.toFixed(digits) : '\u2013';
}

// A JSON value in the page's unit; NaN for null (no solution), which
// arithmetic would turn into 0.
function scaled(value, scale) {
  return typeof value === 'number' ? value * scale : NaN;
}

// printf("%.2e"): a two-digit exponent with its sign (JavaScript writes e-3).
function exponential(value, digits) {
  if (!Number.isFinite(value)) return '\u2013';
  const [mantissa, exponent] = value.toExponential(digits).split('e');
  const e = parseInt(exponent, 10);
  return mantissa + 'e' + (e < 0 ? '-' : '+') + String(Math.abs(e)).padStart(2, '0');
}

function utcText(timeNs, withSeconds) {
  if (!timeNs) return '\u2013';
  const iso = new Date(timeNs / 1e6).toISOString();
  return withSeconds ? iso.slice(0, 19).replace('T', ' ') + ' UTC' : iso.slice(11, 16);
}

function element(tag, attributes, text) {
  const e = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes || {})) e.setAttribute(name, value);
  if (text !== undefined) e.textContent = text;
  return e;
}

function setField(root, field, text) {
  const e = root.querySelector('[data-field="' + field + '"]');
  if (e) e.textContent = text;
}

function rejectionText(rejections) {
  const parts = Object.entries(rejections || {})
                    .filter(([, count]) => count > 0)
                    .map(([reason, count]) => reason + ' ' + count);
  return parts.length ? parts.join(', ') : 'none';
}

// Which components a radar shows: the three always, elevation and time
// offset where its estimate or its history has them.
function componentsOf(radar, points) {
  return COMPONENTS.filter((c, i) => i < 3 || c.key in radar ||
                                     points.some((p) => p[c.key] !== undefined));
}

// A radar's panel, or one per channel of a radar whose PSR and SSR channels
// are estimated apart (its entries in /api/state carry "channel").
function sensorOf(radar) {
  return radar.channel ? radar.radar_id + ' ' + radar.channel : String(radar.radar_id);
}

function makePanel(sensor) {
  const panel = element('section', {class: 'radar', 'data-radar': sensor});
  const left = element('div');
  const title = element('h2', {}, 'radar ' + sensor);
  title.appendChild(element('span', {class: 'status', 'data-field': 'status'}, '\u2013'));
  left.appendChild(title);
  left.appendChild(element('table', {class: 'values'}));
  left.appendChild(element('p', {class: 'feed'}));
  panel.appendChild(left);
  panel.appendChild(element('div', {class: 'charts'}));
  return panel;
}

function panelOf(sensor) {
  let panel = panels.get(sensor);
  if (!panel) {
    panel = makePanel(sensor);
    panels.set(sensor, panel);
    document.getElementById('radars').appendChild(panel);
  }
  return panel;
}

function renderValues(panel, radar, components) {
  const table = panel.querySelector('table.values');
  table.replaceChildren();
  for (const c of components) {
    const row = element('tr');
    row.appendChild(element('th', {}, c.label));
    row.appendChild(
        element('td', {'data-field': c.key}, fixed(scaled(radar[c.key], c.scale), c.digits)));
    row.appendChild(element('td', {}, '\u00b1'));
    row.appendChild(element('td', {'data-field': 'std_' + c.key},
                            fixed(scaled(radar['std_' + c.key], c.scale), c.digits)));
    row.appendChild(element('td', {class: 'unit'}, c.unit));
    table.appendChild(row);
  }
  const obs = element('tr');
  obs.appendChild(element('th', {}, 'obs. used / held'));
  obs.appendChild(element('td', {'data-field': 'observations_used'},
                          String(radar.observations_used ?? '\u2013')));
  obs.appendChild(element('td', {}, '/'));
  obs.appendChild(element('td', {'data-field': 'observations_held'},
                          String(radar.observations_held ?? '\u2013')));
  table.appendChild(obs);
}

function renderFeed(panel, feed) {
  const p = panel.querySelector('p.feed');
  p.replaceChildren();
  if (!feed) {
    p.textContent = 'no plot received';
    return;
  }
  const items = [
    ['plots', feed.plots_received],
    ['rejected', rejectionText(feed.rejections)],
    ['gaps', feed.sequence_gaps],
    ['missing', feed.plots_missing],
    ['repeats', feed.sequence_repeats],
    ['writer changes', feed.writer_changes],
    ['last plot', utcText(feed.last_plot_time_ns, true)],
  ];
  items.forEach(([name, value], i) => {
    if (i > 0) p.appendChild(document.createTextNode(' \u00b7 '));
    p.appendChild(document.createTextNode(name + ' '));
    p.appendChild(element('span', {'data-field': 'feed_' + name.replace(' ', '_')}, String(value)));
  });
}

// A step of 1, 2 or 5 times a power of ten giving about `count` ticks.
function niceStep(span, count) {
  const raw = span / count;
  const power = Math.pow(10, Math.floor(Math.log10(raw)));
  for (const m of [1, 2, 5, 10]) {
    if (m * power >= raw) return m * power;
  }
  return 10 * power;
}

const TIME_STEPS_S = [1, 2, 5, 10, 30, 60, 120, 300, 600, 900, 1800, 3600, 7200, 10800, 21600,
                      43200, 86400];

function median(values) {
  if (!values.length) return NaN;
  const sorted = values.slice().sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
}

// One component's curve over the measurement clock: a step per published
// estimate, held until the next one (and to the clock now), its +-1 sigma
// band behind it, each step in its status's colour.
function drawChart(canvas, component, points, clockNs) {
  const ratio = window.devicePixelRatio || 1;
  const width = canvas.clientWidth || 300;
  const height = canvas.clientHeight || 150;
  canvas.width = Math.round(width * ratio);
  canvas.height = Math.round(height * ratio);
  const g = canvas.getContext('2d');
  g.setTransform(ratio, 0, 0, ratio, 0, 0);
  g.clearRect(0, 0, width, height);
  g.font = '11px "DejaVu Sans", Arial, sans-serif';
  g.fillStyle = '#1d2430';
  g.textBaseline = 'top';
  g.fillText(component.label + ' (' + component.unit + ')', 4, 2);

  const data = points.filter((p) => Number.isFinite(p[component.key])).map((p) => ({
    t: p.time_ns / 1e9,
    v: p[component.key] * component.scale,
    s: Number.isFinite(p['std_' + component.key]) ? p['std_' + component.key] * component.scale
                                                   : NaN,
    status: p.status,
  }));
  const left = 62, right = 8, top = 18, bottom = 18;
  const plotWidth = width - left - right, plotHeight = height - top - bottom;
  g.strokeStyle = '#d5dae2';
  g.strokeRect(left, top, plotWidth, plotHeight);
  if (!data.length) {
    g.fillStyle = '#5b6575';
    g.fillText('no solution yet', left + 8, top + 8);
    return;
  }
  const t0 = data[0].t;
  let t1 = Math.max(data[data.length - 1].t, clockNs ? clockNs / 1e9 : 0);
  if (t1 - t0 < 60) t1 = t0 + 60;
  // The y axis follows every value and the bands no wider than three times
  // the median: a first solve's sigma would otherwise flatten the curve.
  const typical = median(data.filter((d) => Number.isFinite(d.s)).map((d) => d.s));
  let lo = Infinity, hi = -Infinity;
  for (const d of data) {
    lo = Math.min(lo, d.v);
    hi = Math.max(hi, d.v);
    if (Number.isFinite(d.s) && d.s <= 3 * typical) {
      lo = Math.min(lo, d.v - d.s);
      hi = Math.max(hi, d.v + d.s);
    }
  }
  if (hi - lo < 1e-12) {
    const pad = Math.abs(hi) * 0.01 || Math.pow(10, -component.digits);
    lo -= pad;
    hi += pad;
  }
  const margin = 0.08 * (hi - lo);
  lo -= margin;
  hi += margin;
  const x = (t) => left + (t - t0) / (t1 - t0) * plotWidth;
  const y = (v) => top + (hi - v) / (hi - lo) * plotHeight;

  // Grid and labels.
  g.textBaseline = 'middle';
  g.textAlign = 'right';
  const step = niceStep(hi - lo, 4);
  const decimals = Math.max(0, -Math.floor(Math.log10(step)));
  for (let v = Math.ceil(lo / step) * step; v <= hi; v += step) {
    g.strokeStyle = Math.abs(v) < step / 1e6 ? '#9aa3ad' : '#eceff3';
    g.beginPath();
    g.moveTo(left, y(v));
    g.lineTo(left + plotWidth, y(v));
    g.stroke();
    g.fillStyle = '#5b6575';
    g.fillText(v.toFixed(decimals), left - 4, y(v));
  }
  g.textAlign = 'center';
  g.textBaseline = 'top';
  const timeStep = TIME_STEPS_S.find((s) => (t1 - t0) / s <= 5) || 86400;
  for (let t = Math.ceil(t0 / timeStep) * timeStep; t <= t1; t += timeStep) {
    g.fillStyle = '#5b6575';
    g.fillText(utcText(t * 1e9, false), x(t), top + plotHeight + 3);
  }

  g.save();
  g.beginPath();
  g.rect(left, top, plotWidth, plotHeight);
  g.clip();
  // Band: the steps' value +- sigma.
  g.fillStyle = BAND_COLOUR;
  data.forEach((d, i) => {
    if (!Number.isFinite(d.s)) return;
    const end = i + 1 < data.length ? data[i + 1].t : t1;
    g.fillRect(x(d.t), y(d.v + d.s), Math.max(1, x(end) - x(d.t)), y(d.v - d.s) - y(d.v + d.s));
  });
  // Curve: horizontal at each estimate, vertical to the next.
  g.lineWidth = 2;
  data.forEach((d, i) => {
    const end = i + 1 < data.length ? data[i + 1].t : t1;
    g.strokeStyle = STATUS_COLOURS[d.status] || NO_STATUS_COLOUR;
    g.beginPath();
    g.moveTo(x(d.t), y(d.v));
    g.lineTo(x(end), y(d.v));
    if (i + 1 < data.length) g.lineTo(x(end), y(data[i + 1].v));
    g.stroke();
  });
  g.restore();
}

function renderRadar(radar, clockNs) {
  const panel = panelOf(sensorOf(radar));
  const points = history.get(sensorOf(radar)) || [];
  const status = radar.status || 'UNKNOWN RADAR';
  const badge = panel.querySelector('[data-field="status"]');
  badge.textContent = status;
  badge.style.background = STATUS_COLOURS[radar.status] || NO_STATUS_COLOUR;
  panel.style.borderLeftColor = STATUS_COLOURS[radar.status] || NO_STATUS_COLOUR;
  panel.dataset.status = status;
  if (!radar.known) {
    panel.querySelector('table.values').replaceChildren(
        element('caption', {}, 'not a radar of this estimator: its plots are rejected'));
    panel.querySelector('.charts').replaceChildren();
    renderFeed(panel, radar.feed);
    return;
  }
  const components = componentsOf(radar, points);
  renderValues(panel, radar, components);
  renderFeed(panel, radar.feed);
  const charts = panel.querySelector('.charts');
  if (charts.children.length !== components.length) {
    charts.replaceChildren(...components.map((c) => element('canvas', {'data-chart': c.key})));
  }
  components.forEach((c, i) => drawChart(charts.children[i], c, points, clockNs));
}

function renderService(state) {
  const section = document.getElementById('service');
  setField(document, 'estimator_id', state.estimator_id);
  setField(section, 'clock', utcText(state.clock_time_ns, true));
  setField(section, 'deg_kind', state.deg_kind);
  setField(section, 'deg', exponential(state.deg, 2));
  const feed = state.feed;
  setField(section, 'plots_received', String(feed.plots_received));
  setField(section, 'plots_rejected', String(feed.plots_rejected));
  setField(section, 'observations_formed', String(feed.observations_formed));
  setField(section, 'observations_held', String(feed.observations_held));
  setField(section, 'estimates_computed', String(feed.estimates_computed));
  setField(section, 'queue_depth', String(feed.queue_depth));
  setField(section, 'time_reference', state.time_reference || 'not estimated');
  setField(section, 'rejections', 'rejected by reason: ' + rejectionText(feed.rejections));
  // ADS-B, where the service reads it: its counts and the aircraft refused.
  const adsb = section.querySelector('[data-field="adsb"]');
  if (state.adsb) {
    const refused = state.adsb.addresses_rejected.map(
        (a) => a.toString(16).toUpperCase().padStart(6, '0'));
    adsb.textContent = 'ADS-B: ' + state.adsb.received + ' received, ' + state.adsb.accepted +
        ' held in all, ' + state.adsb.used + ' used, rejected by reason: ' +
        rejectionText(state.adsb.rejections) + '; aircraft refused: ' +
        (refused.length ? refused.join(', ') : 'none');
  }
  adsb.hidden = !state.adsb;
  const notice = section.querySelector('[data-field="notice"]');
  const notes = [];
  if (state.feed_silent) notes.push('feed silent: no plot for feed_silence_s, every radar STALE');
  if (state.message) notes.push(state.message);
  notice.textContent = notes.join('; ');
  notice.hidden = notes.length === 0;
  const legend = document.getElementById('status-legend');
  if (!legend.children.length) {
    for (const [name, colour] of Object.entries(STATUS_COLOURS)) {
      const swatch = element('span', {class: 'swatch'}, name);
      swatch.style.background = colour;
      legend.appendChild(swatch);
    }
  }
  section.hidden = false;
}

// Appends the answer's new points to each radar's history, oldest beyond
// the service's history_points dropped as the service drops them.
function merge(state) {
  historyPoints = state.history_points || historyPoints;
  for (const radar of state.radars) {
    const points = history.get(sensorOf(radar)) || [];
    for (const p of radar.history || []) {
      if (!points.length || p.index > points[points.length - 1].index) points.push(p);
    }
    if (points.length > historyPoints) points.splice(0, points.length - historyPoints);
    history.set(sensorOf(radar), points);
  }
  lastIndex = Math.max(lastIndex, state.last_index || 0);
}

function render(state) {
  renderService(state);
  for (const radar of state.radars) renderRadar(radar, state.clock_time_ns);
  const placeholder = document.getElementById('placeholder');
  if (placeholder) placeholder.remove();
  const view = document.getElementById('view');
  view.dataset.state = 'live';
  view.dataset.lastIndex = String(lastIndex);
}

function showConnection(stateName, text) {
  const connection = document.getElementById('connection');
  connection.dataset.state = stateName;
  connection.textContent = text;
}

// When the service's view began (/api/state's started_ns): another value is
// another run of the service, whose history replaces the one held.
let startedNs = null;

async function poll() {
  try {
    const response = await fetch('api/state?since=' + lastIndex, {cache: 'no-store'});
    if (!response.ok) throw new Error('HTTP ' + response.status);
    const state = await response.json();
    const restarted = (startedNs !== null && state.started_ns !== startedNs) ||
                      (state.last_index || 0) < lastIndex;
    startedNs = state.started_ns;
    if (restarted) {
      // The service restarted: its indices begin again.
      history.clear();
      lastIndex = 0;
      for (const panel of panels.values()) panel.remove();
      panels.clear();
      setTimeout(poll, 0);
      return;
    }
    merge(state);
    render(state);
    showConnection('live', 'live, updated ' + new Date().toISOString().slice(11, 19) + ' UTC');
  } catch (error) {
    showConnection('lost', 'no answer from /api/state (' + error.message + '), retrying');
  }
  setTimeout(poll, POLL_MS);
}

poll();
