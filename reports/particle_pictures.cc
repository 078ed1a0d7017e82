#include "reports/particle_pictures.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <tuple>

namespace swellcheck::reports
{
  namespace
  {
    struct Colour
    {
      double r, g, b;
    };
    constexpr Colour disk_fill{0.894, 0.894, 0.894}, disk_edge{0.6, 0.6, 0.6},
      bond_colour{0.122, 0.306, 0.62}, tension_colour{0.839, 0.153, 0.157},
      compression_colour{0.122, 0.467, 0.706}, ink{0.1, 0.1, 0.1};

    void set_colour(cairo_t *cr, const Colour &c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

    // Time colour map (viridis-like), s in [0, 1].
    Colour time_colour(double s)
    {
      static const std::array<Colour, 4> stops = {{
        Colour{0.267, 0.005, 0.329}, Colour{0.231, 0.322, 0.545}, Colour{0.129, 0.569, 0.549},
        Colour{0.992, 0.906, 0.145}}};
      s               = std::clamp(s, 0.0, 1.0) * (stops.size() - 1);
      const auto  k   = std::min<std::size_t>(static_cast<std::size_t>(s), stops.size() - 2);
      const double w  = s - k;
      const Colour &a = stops[k], &b = stops[k + 1];
      return {a.r + w * (b.r - a.r), a.g + w * (b.g - a.g), a.b + w * (b.b - a.b)};
    }

    cairo_status_t append_to_string(void *closure, const unsigned char *data, unsigned int length)
    {
      static_cast<std::string *>(closure)->append(reinterpret_cast<const char *>(data), length);
      return CAIRO_STATUS_SUCCESS;
    }

    // An SVG surface writing into a string, and its drawing context.
    class SvgCanvas
    {
    public:
      SvgCanvas(const double width, const double height)
        : surface_(cairo_svg_surface_create_for_stream(append_to_string, &svg_, width, height))
      {
        cairo_svg_surface_restrict_to_version(surface_, CAIRO_SVG_VERSION_1_1);
        context_ = cairo_create(surface_);
        cairo_set_source_rgb(context_, 1, 1, 1);
        cairo_paint(context_);
        cairo_select_font_face(context_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(context_, 13);
      }
      ~SvgCanvas()
      {
        if (context_)
          cairo_destroy(context_);
        if (surface_)
          cairo_surface_destroy(surface_);
      }
      SvgCanvas(const SvgCanvas &)            = delete;
      SvgCanvas &operator=(const SvgCanvas &) = delete;

      cairo_t *context() const { return context_; }

      std::string finish()
      {
        const cairo_status_t drawing = cairo_status(context_);
        cairo_destroy(context_);
        context_ = nullptr;
        cairo_surface_finish(surface_);
        const cairo_status_t writing = cairo_surface_status(surface_);
        cairo_surface_destroy(surface_);
        surface_ = nullptr;
        for (const auto status : {drawing, writing})
          if (status != CAIRO_STATUS_SUCCESS)
            throw std::runtime_error(std::string("cairo failed to draw a particle picture: ") +
                                     cairo_status_to_string(status));
        return svg_;
      }

    private:
      std::string      svg_;
      cairo_surface_t *surface_ = nullptr;
      cairo_t         *context_ = nullptr;
    };

    // The plot area in pixels and the map from lengths (D_min = 1) to it,
    // with equal scales on both axes.
    struct Frame
    {
      double left, top, width, height;
      double x_min, y_min, scale;
      double x_max() const { return x_min + width / scale; }
      double y_max() const { return y_min + height / scale; }
      double px(const double x) const { return left + (x - x_min) * scale; }
      double py(const double y) const { return top + height - (y - y_min) * scale; }
    };

    constexpr double canvas_width = 640, canvas_height = 620;

    Frame frame_around(const SnapshotPicture &snapshot, const double right_margin)
    {
      double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
      if (!snapshot.disks.empty())
        {
          x0 = y0 = std::numeric_limits<double>::infinity();
          x1 = y1 = -std::numeric_limits<double>::infinity();
          for (const auto &d : snapshot.disks)
            {
              x0 = std::min(x0, d.x - 0.5 * d.diameter), x1 = std::max(x1, d.x + 0.5 * d.diameter);
              y0 = std::min(y0, d.y - 0.5 * d.diameter), y1 = std::max(y1, d.y + 0.5 * d.diameter);
            }
        }
      const double pad = 0.03 * std::max(x1 - x0, y1 - y0);
      x0 -= pad, x1 += pad, y0 -= pad, y1 += pad;
      Frame f;
      f.left   = 72;
      f.top    = 48;
      f.width  = canvas_width - f.left - right_margin;
      f.height = canvas_height - f.top - 56;
      f.scale  = std::min(f.width / (x1 - x0), f.height / (y1 - y0));
      // Centre the data; the frame keeps its size.
      f.x_min = 0.5 * (x0 + x1) - 0.5 * f.width / f.scale;
      f.y_min = 0.5 * (y0 + y1) - 0.5 * f.height / f.scale;
      return f;
    }

    // A tick spacing of 1, 2 or 5 times a power of ten, about range / 6.
    double nice_step(const double range)
    {
      const double raw       = range / 6.0;
      const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
      for (const double m : {1.0, 2.0, 5.0})
        if (m * magnitude >= raw)
          return m * magnitude;
      return 10.0 * magnitude;
    }

    std::string tick_label(const double value)
    {
      char text[32];
      std::snprintf(text, sizeof text, "%g", std::abs(value) < 1e-12 ? 0.0 : value);
      return text;
    }

    void show_text(cairo_t *cr, const double x, const double y, const std::string &text,
                   const double align_x, const double align_y, const double angle = 0.0)
    {
      cairo_text_extents_t e;
      cairo_text_extents(cr, text.c_str(), &e);
      cairo_save(cr);
      cairo_translate(cr, x, y);
      cairo_rotate(cr, angle);
      cairo_move_to(cr, -align_x * e.width - e.x_bearing, -align_y * e.height - e.y_bearing);
      cairo_show_text(cr, text.c_str());
      cairo_restore(cr);
    }

    void draw_axes(cairo_t *cr, const Frame &f)
    {
      set_colour(cr, ink);
      cairo_set_line_width(cr, 1.0);
      cairo_rectangle(cr, f.left, f.top, f.width, f.height);
      cairo_stroke(cr);
      const double step = nice_step(std::min(f.x_max() - f.x_min, f.y_max() - f.y_min));
      for (double x = std::ceil(f.x_min / step) * step; x <= f.x_max(); x += step)
        {
          cairo_move_to(cr, f.px(x), f.top + f.height);
          cairo_rel_line_to(cr, 0, -6);
          cairo_stroke(cr);
          show_text(cr, f.px(x), f.top + f.height + 6, tick_label(x), 0.5, 0.0);
        }
      for (double y = std::ceil(f.y_min / step) * step; y <= f.y_max(); y += step)
        {
          cairo_move_to(cr, f.left, f.py(y));
          cairo_rel_line_to(cr, 6, 0);
          cairo_stroke(cr);
          show_text(cr, f.left - 6, f.py(y), tick_label(y), 1.0, 0.5);
        }
      show_text(cr, f.left + 0.5 * f.width, canvas_height - 8, "x (dimensionless, D_min = 1)", 0.5, 1.0);
      show_text(cr, 18, f.top + 0.5 * f.height, "y (dimensionless, D_min = 1)", 0.5, 0.0, -M_PI / 2);
    }

    // All disks as one path, filled and stroked once: one SVG element
    // instead of one per disk.
    void draw_disks(cairo_t *cr, const Frame &f, const SnapshotPicture &snapshot)
    {
      cairo_new_path(cr);
      for (const auto &d : snapshot.disks)
        {
          cairo_new_sub_path(cr);
          cairo_arc(cr, f.px(d.x), f.py(d.y), 0.5 * d.diameter * f.scale, 0, 2 * M_PI);
        }
      set_colour(cr, disk_fill);
      cairo_fill_preserve(cr);
      set_colour(cr, disk_edge);
      cairo_set_line_width(cr, 0.5);
      cairo_stroke(cr);
    }

    // Adds a contact to the current path (stroked by the caller).
    void add_segment(cairo_t *cr, const Frame &f, const ContactSegment &c)
    {
      cairo_move_to(cr, f.px(c.x0), f.py(c.y0));
      cairo_line_to(cr, f.px(c.x1), f.py(c.y1));
    }

    void clip_to(cairo_t *cr, const Frame &f)
    {
      cairo_save(cr);
      cairo_rectangle(cr, f.left, f.top, f.width, f.height);
      cairo_clip(cr);
    }

    /// Draws the particle layer (`draw(cr)` in the picture's coordinates)
    /// inside the frame: as vector paths, or, for a sample of more than
    /// `vector_picture_element_limit` disks and contacts, into an image of
    /// `raster_pixels_per_point` pixels a point that the SVG embeds as one
    /// PNG (the axes, legend and colour bar stay vectors). A 100000-disk
    /// snapshot as paths is 24 MB of SVG; as an image about 1 MB, and at
    /// 1.3 points a disk no detail is lost.
    template <typename Draw>
    void draw_particle_layer(cairo_t *cr, const Frame &f, const SnapshotPicture &snapshot, const Draw &draw)
    {
      if (snapshot.disks.size() + snapshot.contacts.size() <= vector_picture_element_limit)
        {
          clip_to(cr, f);
          draw(cr);
          cairo_restore(cr);
          return;
        }
      const double     k     = raster_pixels_per_point;
      cairo_surface_t *image = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(std::ceil(f.width * k)),
                                                          static_cast<int>(std::ceil(f.height * k)));
      cairo_t *layer = cairo_create(image);
      cairo_set_source_rgb(layer, 1, 1, 1); // the canvas's white: the image has no alpha
      cairo_paint(layer);
      cairo_scale(layer, k, k);
      cairo_translate(layer, -f.left, -f.top);
      draw(layer);
      const cairo_status_t drawn = cairo_status(layer);
      cairo_destroy(layer);
      cairo_surface_flush(image);
      if (drawn == CAIRO_STATUS_SUCCESS)
        {
          clip_to(cr, f);
          cairo_translate(cr, f.left, f.top);
          cairo_scale(cr, 1.0 / k, 1.0 / k);
          cairo_set_source_surface(cr, image, 0.0, 0.0);
          cairo_paint(cr);
          cairo_restore(cr);
        }
      cairo_surface_destroy(image);
      if (drawn != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(std::string("cairo failed to draw a particle picture's image: ") +
                                 cairo_status_to_string(drawn));
    }

    struct LegendEntry
    {
      Colour      colour;
      double      line_width; ///< 0: a dot
      std::string label;
    };

    void draw_legend(cairo_t *cr, const Frame &f, const std::vector<LegendEntry> &entries)
    {
      double x = f.left;
      const double y = f.top - 20;
      for (const auto &e : entries)
        {
          set_colour(cr, e.colour);
          if (e.line_width > 0)
            {
              cairo_set_line_width(cr, e.line_width);
              cairo_move_to(cr, x, y);
              cairo_line_to(cr, x + 26, y);
              cairo_stroke(cr);
            }
          else
            {
              cairo_arc(cr, x + 13, y, 3.5, 0, 2 * M_PI);
              cairo_fill(cr);
            }
          set_colour(cr, ink);
          show_text(cr, x + 32, y, e.label, 0.0, 0.5);
          cairo_text_extents_t extents;
          cairo_text_extents(cr, e.label.c_str(), &extents);
          x += 32 + extents.x_advance + 22;
        }
    }
  } // namespace

  double largest_normal_force(const SnapshotPicture &snapshot)
  {
    double largest = 0.0;
    for (const auto &c : snapshot.contacts)
      largest = std::max(largest, std::abs(c.normal_force));
    return largest;
  }

  std::string sample_picture_svg(const SnapshotPicture &snapshot)
  {
    SvgCanvas    canvas(canvas_width, canvas_height);
    cairo_t     *cr = canvas.context();
    const Frame  f  = frame_around(snapshot, 24);
    draw_particle_layer(cr, f, snapshot, [&](cairo_t *layer) {
      draw_disks(layer, f, snapshot);
      set_colour(layer, bond_colour);
      cairo_set_line_width(layer, 0.8);
      for (const auto &c : snapshot.contacts)
        if (c.bonded)
          add_segment(layer, f, c);
      cairo_stroke(layer);
    });
    draw_axes(cr, f);
    draw_legend(cr, f, {{disk_edge, 0, "disk (to scale)"}, {bond_colour, 1.5, "bonded contact"}});
    return canvas.finish();
  }

  std::string normal_force_picture_svg(const SnapshotPicture &snapshot)
  {
    SvgCanvas   canvas(canvas_width, canvas_height);
    cairo_t    *cr      = canvas.context();
    const Frame f       = frame_around(snapshot, 24);
    const double largest = largest_normal_force(snapshot);
    // Widths rounded to 1/20 px, so that contacts of one colour and width
    // share one path (one SVG element); weakest first, so that the strong
    // chains are drawn on top.
    struct Stroke
    {
      long        width_twentieths;
      bool        tensile;
      std::size_t contact;
    };
    std::vector<Stroke> strokes;
    if (largest > 0.0)
      for (std::size_t k = 0; k < snapshot.contacts.size(); ++k)
        {
          const double force = snapshot.contacts[k].normal_force;
          const long   width = std::lround(20.0 * largest_force_line_width * std::abs(force) / largest);
          if (width > 0)
            strokes.push_back({width, force < 0.0, k});
        }
    std::sort(strokes.begin(), strokes.end(), [](const Stroke &a, const Stroke &b) {
      return std::tie(a.width_twentieths, a.tensile) < std::tie(b.width_twentieths, b.tensile);
    });
    draw_particle_layer(cr, f, snapshot, [&](cairo_t *layer) {
      draw_disks(layer, f, snapshot);
      cairo_set_line_cap(layer, CAIRO_LINE_CAP_ROUND);
      for (std::size_t first = 0; first < strokes.size();)
        {
          std::size_t last = first;
          while (last < strokes.size() && strokes[last].width_twentieths == strokes[first].width_twentieths &&
                 strokes[last].tensile == strokes[first].tensile)
            add_segment(layer, f, snapshot.contacts[strokes[last++].contact]);
          set_colour(layer, strokes[first].tensile ? tension_colour : compression_colour);
          cairo_set_line_width(layer, strokes[first].width_twentieths / 20.0);
          cairo_stroke(layer);
          first = last;
        }
      cairo_set_line_cap(layer, CAIRO_LINE_CAP_BUTT);
    });
    draw_axes(cr, f);
    draw_legend(cr, f, {{tension_colour, 3, "tension (f_n < 0)"},
                        {compression_colour, 3, "compression (f_n > 0)"}});
    return canvas.finish();
  }

  std::string crack_picture_svg(const SnapshotPicture &snapshot, const std::vector<BrokenBond> &breaks)
  {
    SvgCanvas   canvas(canvas_width, canvas_height);
    cairo_t    *cr = canvas.context();
    const Frame f  = frame_around(snapshot, 120);
    double      t0 = 0.0, t1 = 1.0;
    if (!breaks.empty())
      {
        const auto [lo, hi] = std::minmax_element(breaks.begin(), breaks.end(),
          [](const BrokenBond &a, const BrokenBond &b) { return a.time < b.time; });
        t0 = lo->time, t1 = hi->time;
        if (t1 - t0 <= 1e-12 * std::max(1.0, std::abs(t1)))
          t0 -= 1.0, t1 += 1.0;
      }
    draw_particle_layer(cr, f, snapshot, [&](cairo_t *layer) {
      draw_disks(layer, f, snapshot);
      cairo_set_line_width(layer, 0.6);
      for (const auto &b : breaks)
        {
          cairo_new_path(layer);
          cairo_arc(layer, f.px(b.x), f.py(b.y), 3.5, 0, 2 * M_PI);
          set_colour(layer, time_colour((b.time - t0) / (t1 - t0)));
          cairo_fill_preserve(layer);
          set_colour(layer, ink);
          cairo_stroke(layer);
        }
    });
    draw_axes(cr, f);
    if (breaks.empty())
      {
        cairo_set_font_size(cr, 18);
        show_text(cr, f.left + 0.5 * f.width, f.top + 0.5 * f.height, "no bond broke", 0.5, 0.5);
        cairo_set_font_size(cr, 13);
        return canvas.finish();
      }
    draw_legend(cr, f, {{time_colour(0.5), 0, "broken bond, coloured by the time it broke"}});

    // The colour bar: time from bottom (first break) to top (last).
    const double bar_left = f.left + f.width + 16, bar_width = 14;
    for (int k = 0; k < 64; ++k)
      {
        set_colour(cr, time_colour((k + 0.5) / 64.0));
        cairo_rectangle(cr, bar_left, f.top + f.height * (1.0 - (k + 1) / 64.0), bar_width,
                        f.height / 64.0 + 0.5);
        cairo_fill(cr);
      }
    set_colour(cr, ink);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, bar_left, f.top, bar_width, f.height);
    cairo_stroke(cr);
    const double step = nice_step((t1 - t0) * 1.2);
    for (double t = std::ceil(t0 / step) * step; t <= t1 + 1e-9 * step; t += step)
      {
        const double y = f.top + f.height * (1.0 - (t - t0) / (t1 - t0));
        cairo_move_to(cr, bar_left + bar_width, y);
        cairo_rel_line_to(cr, 4, 0);
        cairo_stroke(cr);
        show_text(cr, bar_left + bar_width + 6, y, tick_label(t), 0.0, 0.5);
      }
    show_text(cr, canvas_width - 8, f.top + 0.5 * f.height, "time of the break t (dimensionless)",
              0.5, 1.0, -M_PI / 2);
    return canvas.finish();
  }
} // namespace swellcheck::reports
