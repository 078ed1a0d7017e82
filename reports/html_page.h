// The pieces of the HTML pages (a scene's report, the run index): escaping,
// numbers, SVG inlined so that the page needs no other file, the page frame.
#pragma once

#include <string>
#include <vector>

namespace swellcheck::reports
{
  /// Text with &, <, >, " and ' escaped for HTML.
  std::string html_escape(const std::string &text);

  /// A number with `digits` significant digits ("—" if not finite).
  std::string format_number(double value, int digits = 4);

  /// An SVG document (as gnuplot writes it) made fit to stand inside HTML:
  /// the XML prolog dropped, and every id and reference to an id prefixed
  /// with `id_prefix` so that several pictures in one page do not share ids.
  std::string svg_for_html(const std::string &svg, const std::string &id_prefix);

  /// A <table> with a header row; cells are HTML already.
  std::string html_table(const std::vector<std::string>              &header,
                         const std::vector<std::vector<std::string>> &rows,
                         const std::string                           &css_class = "");

  /// A whole page: doctype, head with the style sheet inlined, `body`.
  std::string html_page(const std::string &title, const std::string &body);

  /// A pass/fail mark as HTML (class pass or fail).
  std::string verdict_badge(bool pass, const std::string &text);
} // namespace swellcheck::reports
