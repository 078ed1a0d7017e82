#include "reports/lesson_page.h"

#include "reports/html_page.h"
#include "rundir/csv_reader.h"
#include "rundir/json_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace swellcheck::reports
{
  namespace
  {
    /// A number rounded to `decimals` places, as JSON keeps it short.
    double rounded(const double value, const int decimals)
    {
      const double scale = std::pow(10.0, decimals);
      return std::round(value * scale) / scale;
    }

    // The page's script: every run's canvas, slider, play button and R(t)
    // chart, drawn from the embedded JSON.
    const char *const lesson_script = R"js(
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('lesson-data').textContent);
  var wanted = {};
  location.hash.replace(/^#/, '').split('&').forEach(function (pair) {
    var kv = pair.split('=');
    if (kv.length === 2) wanted[kv[0]] = parseInt(kv[1], 10);
  });
  Object.keys(data.runs).forEach(function (id) {
    var run = data.runs[id];
    var canvas = document.getElementById(id + '-network');
    var chart = document.getElementById(id + '-radius');
    var slider = document.getElementById(id + '-slider');
    var label = document.getElementById(id + '-label');
    var play = document.getElementById(id + '-play');
    var ctx = canvas.getContext('2d');
    var first = run.snapshots[0];
    var xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
    for (var k = 0; k < first.x.length; ++k) {
      var r = run.d[k] / 2;
      xmin = Math.min(xmin, first.x[k] - r); xmax = Math.max(xmax, first.x[k] + r);
      ymin = Math.min(ymin, first.y[k] - r); ymax = Math.max(ymax, first.y[k] + r);
    }
    var scale = 0.96 * Math.min(canvas.width / (xmax - xmin), canvas.height / (ymax - ymin));
    var X = function (x) { return canvas.width / 2 + (x - (xmin + xmax) / 2) * scale; };
    var Y = function (y) { return canvas.height / 2 - (y - (ymin + ymax) / 2) * scale; };
    function drawNetwork(s) {
      var snap = run.snapshots[s];
      ctx.clearRect(0, 0, canvas.width, canvas.height);
      ctx.strokeStyle = '#c8c8c8';
      ctx.lineWidth = 0.6;
      for (var k = 0; k < snap.x.length; ++k) {
        ctx.beginPath();
        ctx.arc(X(snap.x[k]), Y(snap.y[k]), run.d[k] / 2 * scale, 0, 2 * Math.PI);
        ctx.stroke();
      }
      var c = snap.c;
      for (var m = 0; m + 4 < c.length; m += 5) {
        var f = c[m + 4];
        if (f === 0) continue;
        ctx.strokeStyle = f > 0 ? '#1f5fb4' : '#d62728';
        ctx.lineWidth = 0.4 + 4.0 * Math.abs(f);
        ctx.beginPath();
        ctx.moveTo(X(c[m]), Y(c[m + 1]));
        ctx.lineTo(X(c[m + 2]), Y(c[m + 3]));
        ctx.stroke();
      }
      // The bonds broken by this snapshot's time: black crosses at their contact points.
      ctx.strokeStyle = '#000'; ctx.lineWidth = 1.6;
      for (var b = 0; b + 2 < run.breaks.length; b += 3) {
        if (run.breaks[b] > snap.t + 1e-9) continue;
        var bx = X(run.breaks[b + 1]), by = Y(run.breaks[b + 2]), h = 3.5;
        ctx.beginPath(); ctx.moveTo(bx - h, by - h); ctx.lineTo(bx + h, by + h);
        ctx.moveTo(bx - h, by + h); ctx.lineTo(bx + h, by - h); ctx.stroke();
      }
    }
    function drawChart(s) {
      var g = chart.getContext('2d');
      var w = chart.width, h = chart.height, pad = 30;
      g.clearRect(0, 0, w, h);
      var t = run.rt, v = run.rv;
      if (t.length < 2) return;
      var vmin = Math.min.apply(null, v), vmax = Math.max.apply(null, v);
      if (vmax === vmin) vmax = vmin + 1e-12;
      var tx = function (x) { return pad + (x - t[0]) / (t[t.length - 1] - t[0]) * (w - 2 * pad); };
      var ty = function (y) { return h - pad / 2 - (y - vmin) / (vmax - vmin) * (h - pad); };
      g.strokeStyle = '#999'; g.lineWidth = 1;
      g.strokeRect(pad, pad / 2, w - 2 * pad, h - pad);
      g.strokeStyle = '#1f5fb4'; g.lineWidth = 2;
      g.beginPath();
      for (var k = 0; k < t.length; ++k) (k ? g.lineTo : g.moveTo).call(g, tx(t[k]), ty(v[k]));
      g.stroke();
      var now = run.snapshots[s].t;
      g.strokeStyle = '#d62728'; g.lineWidth = 1.5;
      g.beginPath(); g.moveTo(tx(now), pad / 2); g.lineTo(tx(now), h - pad / 2); g.stroke();
      g.fillStyle = '#333'; g.font = '11px sans-serif';
      g.fillText('R(t)/R0: ' + vmin.toFixed(5) + ' to ' + vmax.toFixed(5), pad + 4, pad / 2 + 12);
    }
    function show(s) {
      s = Math.max(0, Math.min(run.snapshots.length - 1, s));
      slider.value = s;
      drawNetwork(s);
      drawChart(s);
      slider.dispatchEvent(new CustomEvent('snapshot', {detail: s}));
      var snap = run.snapshots[s];
      var broken = 0;
      for (var b = 0; b < run.breaks.length; b += 3) broken += run.breaks[b] <= snap.t + 1e-9 ? 1 : 0;
      label.textContent = 't = ' + snap.t.toPrecision(4) + ', R/R0 = ' + snap.R.toFixed(6) + ', ' + broken + ' broken' +
        ', largest |f_n| = ' + (run.fmax * snap.fmax).toPrecision(3) + ' (snapshot ' + (snap.n + 1) + ' of ' +
        run.total + (run.total > run.snapshots.length ? ', ' + run.snapshots.length + ' of them in this page' : '') + ')';
    }
    var timer = null;
    play.addEventListener('click', function () {
      if (timer) { clearInterval(timer); timer = null; play.textContent = 'play'; return; }
      play.textContent = 'pause';
      if (+slider.value >= run.snapshots.length - 1) show(0);
      timer = setInterval(function () {
        if (+slider.value >= run.snapshots.length - 1) { clearInterval(timer); timer = null; play.textContent = 'play'; return; }
        show(+slider.value + 1);
      }, 350);
    });
    slider.addEventListener('input', function () { show(+slider.value); });
    show(id in wanted ? wanted[id] : 0);
  });
  // Coarse graining in the page: sigma = sum over bonds of f_n L n(x)n / A,
  // compression positive, in annuli about the centre, and in eight sectors
  // of each annulus for the standard error of the mean.
  Array.prototype.forEach.call(document.querySelectorAll('.cg-widget'), function (box) {
    var id = box.getAttribute('data-run'), run = data.runs[id];
    var runSlider = document.getElementById(id + '-slider');
    var snap = run.snapshots[+box.getAttribute('data-snapshot')];
    var canvas = document.getElementById(id + '-cg'), g = canvas.getContext('2d');
    var width = document.getElementById(id + '-cg-width');
    var label = document.getElementById(id + '-cg-label');
    var cx = run.centre[0], cy = run.centre[1];
    // The continuum at the snapshot's time: the nearest output time's
    // profile, scaled linearly in t and by E.
    function continuumAt(t) {
      if (!run.continuum.length || t <= 0) return null;
      var best = run.continuum[0];
      run.continuum.forEach(function (p) { if (Math.abs(p.t - t) < Math.abs(best.t - t)) best = p; });
      var k = run.continuum_E * t / best.t;
      return {from: best.t, r: best.r, rr: best.rr.map(function (v) { return k * v; }),
              tt: best.tt.map(function (v) { return k * v; })};
    }
    function profile(w) {
      var R = run.R0 * snap.R;
      var n = Math.max(1, Math.floor(R / w)), sectors = 8, out = [];
      for (var a = 0; a < n; ++a) out.push({rr: new Array(sectors).fill(0), tt: new Array(sectors).fill(0)});
      var c = snap.c;
      for (var m = 0; m + 4 < c.length; m += 5) {
        var mx = (c[m] + c[m + 2]) / 2 - cx, my = (c[m + 1] + c[m + 3]) / 2 - cy;
        var r = Math.sqrt(mx * mx + my * my), a = Math.floor(r / w);
        if (a >= n) continue;
        var lx = c[m + 2] - c[m], ly = c[m + 3] - c[m + 1], L = Math.sqrt(lx * lx + ly * ly);
        var er = r > 0 ? [mx / r, my / r] : [1, 0], nr = (lx * er[0] + ly * er[1]) / L, nt = (-lx * er[1] + ly * er[0]) / L;
        var f = c[m + 4] * run.fmax, s = Math.floor(((Math.atan2(my, mx) + Math.PI) / (2 * Math.PI)) * sectors) % sectors;
        out[a].rr[s] += f * L * nr * nr; out[a].tt[s] += f * L * nt * nt;
      }
      return out.map(function (ring, a) {
        var area = Math.PI * (Math.pow((a + 1) * w, 2) - Math.pow(a * w, 2)) / sectors;
        var stats = function (v) {
          var x = v.map(function (s) { return s / area; }), mean = x.reduce(function (p, q) { return p + q; }, 0) / x.length;
          var sd = Math.sqrt(x.reduce(function (p, q) { return p + (q - mean) * (q - mean); }, 0) / (x.length - 1));
          return [mean, sd / Math.sqrt(x.length)];
        };
        return {r: (a + 0.5) * w / R, rr: stats(ring.rr), tt: stats(ring.tt)};
      });
    }
    function draw() {
      var w = +width.value, p = profile(w), pad = 40, W = canvas.width, H = canvas.height;
      var model = continuumAt(snap.t);
      var lo = 0, hi = 0;
      p.forEach(function (q) {
        lo = Math.min(lo, q.rr[0] - q.rr[1], q.tt[0] - q.tt[1]); hi = Math.max(hi, q.rr[0] + q.rr[1], q.tt[0] + q.tt[1]);
      });
      if (model) model.rr.concat(model.tt).forEach(function (v) { lo = Math.min(lo, v); hi = Math.max(hi, v); });
      if (hi === lo) hi = lo + 1e-12;
      var X = function (x) { return pad + x * (W - 2 * pad); }, Y = function (y) { return H - pad - (y - lo) / (hi - lo) * (H - 2 * pad); };
      g.clearRect(0, 0, W, H);
      g.strokeStyle = '#999'; g.lineWidth = 1; g.strokeRect(pad, pad, W - 2 * pad, H - 2 * pad);
      g.beginPath(); g.moveTo(X(0), Y(0)); g.lineTo(X(1), Y(0)); g.stroke();
      [['rr', '#1f5fb4', -3], ['tt', '#d62728', 3]].forEach(function (k) {
        g.strokeStyle = k[1]; g.fillStyle = k[1]; g.lineWidth = 1.5;
        p.forEach(function (q) {
          var x = X(q.r) + k[2], v = q[k[0]];
          g.beginPath(); g.moveTo(x, Y(v[0] - v[1])); g.lineTo(x, Y(v[0] + v[1])); g.stroke();
          g.beginPath(); g.arc(x, Y(v[0]), 3, 0, 2 * Math.PI); g.fill();
        });
      });
      if (model) {
        [['rr', '#1f5fb4'], ['tt', '#d62728']].forEach(function (k) {
          g.strokeStyle = k[1]; g.lineWidth = 1.2; g.setLineDash([5, 4]);
          g.beginPath();
          model.r.forEach(function (r, i) { (i ? g.lineTo : g.moveTo).call(g, X(r), Y(model[k[0]][i])); });
          g.stroke();
          g.setLineDash([]);
        });
      }
      g.fillStyle = '#333'; g.font = '12px sans-serif';
      g.fillText('r / R', W / 2, H - 10);
      g.fillText('stress (compression > 0), t = ' + snap.t.toPrecision(4) + ':  ', pad, pad - 10);
      g.fillStyle = '#1f5fb4'; g.fillText('sigma_rr', pad + 250, pad - 10);
      g.fillStyle = '#d62728'; g.fillText('sigma_tt', pad + 320, pad - 10);
      label.textContent = w + ' D_min: ' + p.length + ' annuli' + (model ? '; dashed: the continuum (rate-exact at E = ' +
        run.continuum_E.toPrecision(3) + ', from t = ' + model.from + ')' : '') +
        (model && run.first_break >= 0 && snap.t > run.first_break
           ? '; after the first break (t = ' + run.first_break.toPrecision(4) + ') the DEM has cracked, the continuum has not'
           : '');
    }
    width.addEventListener('input', draw);
    // The run's slider (and its play button) moves the snapshot.
    if (runSlider) {
      if (+runSlider.value > 0) snap = run.snapshots[+runSlider.value];
      runSlider.addEventListener('snapshot', function (e) { snap = run.snapshots[e.detail]; draw(); });
    }
    draw();
  });
  // Histogram of the bonds' tension -f_n / f_n^y at one snapshot (bonded
  // contacts in tension), the mean and the strongest marked.
  Array.prototype.forEach.call(document.querySelectorAll('.hist-widget'), function (box) {
    var id = box.getAttribute('data-run'), run = data.runs[id];
    var snap = run.snapshots[+box.getAttribute('data-snapshot')];
    var canvas = document.getElementById(id + '-hist'), g = canvas.getContext('2d');
    var tension = [];
    for (var m = 4; m < snap.c.length; m += 5)
      if (snap.c[m] < 0) tension.push(-snap.c[m] * run.fmax / run.yield_force);
    var bins = 20, counts = new Array(bins).fill(0), top = Math.max.apply(null, tension.concat([1e-12]));
    tension.forEach(function (v) { counts[Math.min(bins - 1, Math.floor(v / top * bins))] += 1; });
    var mean = tension.reduce(function (p, q) { return p + q; }, 0) / Math.max(1, tension.length);
    var pad = 40, W = canvas.width, H = canvas.height, most = Math.max.apply(null, counts.concat([1]));
    var X = function (v) { return pad + v / top * (W - 2 * pad); };
    g.strokeStyle = '#999'; g.strokeRect(pad, pad / 2, W - 2 * pad, H - 1.5 * pad);
    g.fillStyle = '#d62728';
    counts.forEach(function (c, k) {
      var h = c / most * (H - 1.5 * pad);
      g.fillRect(X(k * top / bins) + 1, H - pad - h, (W - 2 * pad) / bins - 2, h);
    });
    [[mean, 'mean ' + mean.toFixed(2)], [top, 'strongest ' + top.toFixed(2)]].forEach(function (v) {
      g.strokeStyle = '#333'; g.setLineDash([4, 3]);
      g.beginPath(); g.moveTo(X(v[0]), pad / 2); g.lineTo(X(v[0]), H - pad); g.stroke(); g.setLineDash([]);
      g.fillStyle = '#333'; g.font = '12px sans-serif'; g.fillText(v[1], Math.min(X(v[0]) - 30, W - pad - 90), pad / 2 + 14);
    });
    g.fillText('-f_n / f_n^y of the ' + tension.length + ' bonds in tension, t = ' + snap.t.toPrecision(4), pad, H - 10);
  });
  document.body.setAttribute('data-lesson-ready', 'yes');
})();
)js";

    const char *const lesson_style = R"css(
.lesson-run { display: inline-block; vertical-align: top; margin: 0.5em 1.5em 1em 0; }
.lesson-run canvas { border: 1px solid #ddd; display: block; }
.lesson-controls { margin: 0.3em 0; font-size: 0.9em; }
.lesson-controls input[type=range] { width: 360px; vertical-align: middle; }
.lesson-label { font-size: 0.85em; color: #333; font-variant-numeric: tabular-nums; }
details.question { margin: 0.6em 0; padding: 0.4em 0.6em; background: #f6f8fb; border-left: 3px solid #1f5fb4; }
details.question summary { cursor: pointer; font-weight: bold; }
.legend-compression { color: #1f5fb4; font-weight: bold; }
.legend-tension { color: #d62728; font-weight: bold; }
)css";
  } // namespace

  std::string lesson_run_json(const LessonRun &run)
  {
    nlohmann::json snapshots = nlohmann::json::array();
    double         fmax      = 0.0;
    for (const auto &s : run.snapshots)
      for (const auto &c : s.contacts)
        fmax = std::max(fmax, std::abs(c.normal_force));
    if (!(fmax > 0.0))
      fmax = 1.0;
    for (std::size_t k = 0; k < run.snapshots.size(); ++k)
      {
        const SnapshotPicture &s = run.snapshots[k];
        std::vector<double>    x, y, c;
        double                 largest = 0.0;
        for (const auto &d : s.disks)
          {
            x.push_back(rounded(d.x, 4));
            y.push_back(rounded(d.y, 4));
          }
        for (const auto &segment : s.contacts)
          {
            const double f = segment.normal_force / fmax;
            largest = std::max(largest, std::abs(f));
            for (const double v : {segment.x0, segment.y0, segment.x1, segment.y1})
              c.push_back(rounded(v, 3));
            c.push_back(rounded(f, 3));
          }
        double radius = 1.0;
        for (std::size_t r = 0; r < run.radius_t.size(); ++r)
          if (std::abs(run.radius_t[r] - s.time) <= 1e-9 * std::max(1.0, s.time))
            radius = run.radius_over_R0[r];
        const std::size_t number = k < run.snapshot_numbers.size() ? run.snapshot_numbers[k] : k;
        snapshots.push_back(
          {{"t", s.time}, {"R", radius}, {"fmax", largest}, {"n", number}, {"x", x}, {"y", y}, {"c", c}});
      }
    std::vector<double> diameters;
    if (!run.snapshots.empty())
      for (const auto &d : run.snapshots.front().disks)
        diameters.push_back(rounded(d.diameter, 4));
    return nlohmann::json{{"fmax", fmax},
                          {"centre", {run.centre_x, run.centre_y}},
                          {"continuum", [&] {
                             nlohmann::json profiles = nlohmann::json::array();
                             for (const auto &p : run.continuum)
                               profiles.push_back({{"t", p.t}, {"r", p.r_over_R}, {"rr", p.sigma_rr}, {"tt", p.sigma_tt}});
                             return profiles;
                           }()},
                          {"continuum_E", run.continuum_E},
                          {"yield_force", run.normal_yield_force},
                          {"first_break", run.first_break_time},
                          {"breaks", [&] {
                             std::vector<double> flat; // t, x, y per break
                             for (const auto &b : run.breaks)
                               for (const double v : {b.time, rounded(b.x, 3), rounded(b.y, 3)})
                                 flat.push_back(v);
                             return flat;
                           }()},
                          {"R0", run.R0},
                          {"d", diameters},
                          {"rt", run.radius_t},
                          {"rv", run.radius_over_R0},
                          {"total", std::max(run.snapshots_in_run, run.snapshots.size())},
                          {"snapshots", snapshots}}
      .dump();
  }

  std::vector<std::size_t> snapshots_within_budget(const std::size_t count, const std::size_t kept,
                                                   const std::size_t before_first_break)
  {
    std::vector<std::size_t> chosen;
    if (count == 0)
      return chosen;
    const std::size_t limit = std::max<std::size_t>(kept, 2);
    const auto take = [&](const std::size_t k) {
      if (k < count && chosen.size() < limit &&
          std::find(chosen.begin(), chosen.end(), k) == chosen.end())
        chosen.push_back(k);
    };
    take(count - 1);
    take(before_first_break);
    for (std::size_t i = 0; i < limit; ++i)
      take((i * (count - 1) + (limit - 1) / 2) / (limit - 1));
    for (std::size_t k = 0; k < count; ++k) // the rounded spacing may have met the two above
      take(k);
    std::sort(chosen.begin(), chosen.end());
    return chosen;
  }

  LessonRun read_lesson_run(const std::filesystem::path &dir, const std::string &id, const std::string &caption,
                            const std::size_t element_budget)
  {
    LessonRun run;
    run.id      = id;
    run.caption = caption;
    const nlohmann::json   sample = rundir::read_json_file(dir / "sample/sample.json");
    run.R0       = sample.at("R0").get<double>();
    run.centre_x = sample.at("centre").at(0).get<double>();
    run.centre_y = sample.at("centre").at(1).get<double>();
    run.breaks = read_broken_bonds(dir);
    if (!run.breaks.empty())
      run.first_break_time = run.breaks.front().time;
    // The snapshots the page holds: every one, or within the budget (the
    // first snapshot's disks and contacts the cost of each), read one at a
    // time so that only the kept ones are in memory.
    const std::vector<SnapshotEntry> entries = read_snapshot_index(dir);
    run.snapshots_in_run                     = entries.size();
    std::vector<std::size_t> kept(entries.size());
    for (std::size_t k = 0; k < kept.size(); ++k)
      kept[k] = k;
    std::optional<SnapshotPicture> first; // read for its cost, kept if the page keeps it
    if (element_budget > 0 && !entries.empty())
      {
        first = read_snapshot_picture(entries.front());
        const std::size_t cost = std::max<std::size_t>(1, first->disks.size() + first->contacts.size());
        std::size_t before = 0;
        for (std::size_t k = 0; k < entries.size(); ++k)
          if (run.first_break_time < 0.0 || entries[k].time < run.first_break_time)
            before = k;
        kept = snapshots_within_budget(entries.size(), element_budget / cost, before);
      }
    for (const std::size_t k : kept)
      {
        run.snapshots.push_back(k == 0 && first ? std::move(*first) : read_snapshot_picture(entries[k]));
        run.snapshot_numbers.push_back(k);
      }
    const rundir::CsvTable index = rundir::CsvTable::read(dir / "dem/snapshots.csv");
    index.require_columns({"t", "R"});
    for (std::size_t r = 0; r < index.rows(); ++r)
      {
        run.radius_t.push_back(index.number(r, "t"));
        run.radius_over_R0.push_back(index.number(r, "R") / run.R0);
      }
    return run;
  }

  void add_continuum_profiles(LessonRun &run, const std::filesystem::path &dir, const double E)
  {
    run.continuum_E = E;
    run.continuum.clear();
    const rundir::CsvTable profiles = rundir::CsvTable::read(dir / "continuum/profiles.csv");
    profiles.require_columns({"model", "t", "r_over_R", "sigma_rr", "sigma_tt"});
    for (std::size_t row = 0; row < profiles.rows(); ++row)
      {
        if (profiles.text(row, "model") != "rate-exact")
          continue;
        const double t = profiles.number(row, "t");
        if (run.continuum.empty() || run.continuum.back().t != t)
          run.continuum.push_back({t, {}, {}, {}});
        run.continuum.back().r_over_R.push_back(profiles.number(row, "r_over_R"));
        run.continuum.back().sigma_rr.push_back(profiles.number(row, "sigma_rr"));
        run.continuum.back().sigma_tt.push_back(profiles.number(row, "sigma_tt"));
      }
  }

  std::string coarse_graining_html(const LessonCoarseGraining &cg)
  {
    return "<div class=\"cg-widget\" data-run=\"" + cg.run_id + "\" data-snapshot=\"" + std::to_string(cg.snapshot) +
           "\">\n<canvas id=\"" + cg.run_id + "-cg\" width=\"560\" height=\"320\"></canvas>\n<div "
           "class=\"lesson-controls\">annulus width <input type=\"range\" id=\"" + cg.run_id +
           "-cg-width\" min=\"1\" max=\"6\" step=\"0.5\" value=\"2\" aria-label=\"annulus width\"> <span id=\"" +
           cg.run_id + "-cg-label\"></span></div>\n</div>\n";
  }

  std::string snapshot_slider_html(const LessonRun &run)
  {
    return "<div class=\"lesson-run\" id=\"" + run.id + "\">\n<canvas id=\"" + run.id +
           "-network\" width=\"480\" height=\"480\"></canvas>\n<div class=\"lesson-controls\">"
           "<button type=\"button\" id=\"" + run.id + "-play\">play</button> <input type=\"range\" id=\"" + run.id +
           "-slider\" min=\"0\" max=\"" + std::to_string(std::max<std::size_t>(1, run.snapshots.size()) - 1) +
           "\" value=\"0\" aria-label=\"snapshot\"></div>\n<div class=\"lesson-label\" id=\"" + run.id +
           "-label\"></div>\n<canvas id=\"" + run.id + "-radius\" width=\"480\" height=\"110\"></canvas>\n<p class=\"note\">" +
           run.caption + "</p>\n</div>\n";
  }

  std::string snapshot_sliders_script(const std::vector<const LessonRun *> &runs)
  {
    std::string data = "{\"runs\":{";
    for (std::size_t k = 0; k < runs.size(); ++k)
      data += std::string(k ? "," : "") + "\"" + runs[k]->id + "\":" + lesson_run_json(*runs[k]);
    data += "}}";
    // JSON inside <script>: "</" must not end the element early.
    std::string safe;
    for (const char c : data)
      safe += c == '<' ? std::string("\\u003c") : std::string(1, c);
    return "<script type=\"application/json\" id=\"lesson-data\">" + safe + "</script>\n<script>" +
           lesson_script + "</script>\n";
  }

  std::string with_snapshot_slider_style(std::string page)
  {
    const auto head_end = page.find("</style>");
    if (head_end != std::string::npos)
      page.insert(head_end, lesson_style);
    return page;
  }

  std::string lesson_page_html(const std::vector<LessonStep> &steps, const std::string &version)
  {
    std::string body = "<h1>Self-stresses and cracks from particle swelling: a lesson</h1>\n"
                       "<p class=\"note\">Each step runs a small scene (swellcheck, " +
                       html_escape(version) +
                       "). Move the slider or press play to go through its snapshots: "
                       "<span class=\"legend-compression\">blue</span> bonds are in compression, "
                       "<span class=\"legend-tension\">red</span> in tension, the width grows with the force; "
                       "a black cross marks a bond that has broken. "
                       "Predict each answer before you open it.</p>\n<nav><ol>\n";
    for (const auto &step : steps)
      body += "<li><a href=\"#" + step.id + "\">" + html_escape(step.title) + "</a></li>\n";
    body += "</ol></nav>\n";
    std::vector<const LessonRun *> runs;
    for (std::size_t k = 0; k < steps.size(); ++k)
      {
        const LessonStep &step = steps[k];
        body += "<section id=\"" + step.id + "\" class=\"lesson-step\">\n<h2>" + std::to_string(k + 1) + ". " +
                html_escape(step.title) + "</h2>\n" + step.text + "\n";
        for (const auto &run : step.runs)
          {
            body += snapshot_slider_html(run);
            runs.push_back(&run);
          }
        for (const auto &cg : step.coarse_graining)
          body += coarse_graining_html(cg);
        for (const auto &h : step.tension_histograms)
          body += "<div class=\"hist-widget\" data-run=\"" + h.run_id + "\" data-snapshot=\"" +
                  std::to_string(h.snapshot) + "\">\n<canvas id=\"" + h.run_id + "-hist\" width=\"560\" "
                  "height=\"260\"></canvas>\n</div>\n";
        body += step.figures;
        for (const auto &q : step.questions)
          body += "<details class=\"question\"><summary>" + q.question + "</summary><p>" + q.answer +
                  "</p></details>\n";
        body += "</section>\n";
      }
    body += snapshot_sliders_script(runs);
    return with_snapshot_slider_style(html_page("swellcheck lesson", body));
  }
} // namespace swellcheck::reports
