#include "reports/html_page.h"

#include "rundir/run_directory.h"

#include <cmath>
#include <cstdio>

namespace swellcheck::reports
{
  namespace
  {
    void replace_all(std::string &text, const std::string &from, const std::string &to)
    {
      for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    }

    const char *const style_sheet = R"(
body { font-family: Helvetica, Arial, sans-serif; max-width: 1060px; margin: 1.5em auto; padding: 0 1em; color: #222; line-height: 1.4; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.25em; border-bottom: 1px solid #ccc; padding-bottom: 0.15em; margin-top: 1.8em; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.5em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
td.number { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
.pass { color: #fff; background: #2e7d32; padding: 0.05em 0.45em; border-radius: 3px; font-weight: bold; }
.fail { color: #fff; background: #c62828; padding: 0.05em 0.45em; border-radius: 3px; font-weight: bold; }
figure { margin: 1em 0; }
figure svg { max-width: 100%; height: auto; display: block; border: 1px solid #eee; }
figcaption { font-size: 0.92em; color: #333; margin-top: 0.4em; }
.side-by-side { display: flex; gap: 1em; }
.side-by-side figure { flex: 1; min-width: 0; }
pre { background: #f7f7f7; border: 1px solid #ddd; padding: 0.6em; overflow-x: auto; font-size: 0.85em; }
nav ul { columns: 2; }
.note { color: #555; font-size: 0.92em; }
)";
  } // namespace

  std::string html_escape(const std::string &text)
  {
    std::string out;
    out.reserve(text.size());
    for (const char c : text)
      switch (c)
        {
          case '&': out += "&amp;"; break;
          case '<': out += "&lt;"; break;
          case '>': out += "&gt;"; break;
          case '"': out += "&quot;"; break;
          case '\'': out += "&#39;"; break;
          default: out += c;
        }
    return out;
  }

  std::string format_number(const double value, const int digits)
  {
    if (!std::isfinite(value))
      return "—";
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    return text;
  }

  std::string svg_for_html(const std::string &svg, const std::string &id_prefix)
  {
    const std::size_t start = svg.find("<svg");
    std::string       out   = start == std::string::npos ? svg : svg.substr(start);
    for (const char quote : {'\'', '"'})
      {
        const std::string q(1, quote);
        replace_all(out, "id=" + q, "id=" + q + id_prefix);
        replace_all(out, "href=" + q + "#", "href=" + q + "#" + id_prefix);
      }
    replace_all(out, "url(#", "url(#" + id_prefix);
    return out;
  }

  std::string html_table(const std::vector<std::string>              &header,
                         const std::vector<std::vector<std::string>> &rows,
                         const std::string                           &css_class)
  {
    std::string out = css_class.empty() ? "<table>\n" : "<table class=\"" + css_class + "\">\n";
    out += "<tr>";
    for (const auto &h : header)
      out += "<th>" + h + "</th>";
    out += "</tr>\n";
    for (const auto &row : rows)
      {
        out += "<tr>";
        for (const auto &cell : row)
          out += cell.rfind("<td", 0) == 0 ? cell : "<td>" + cell + "</td>";
        out += "</tr>\n";
      }
    return out + "</table>\n";
  }

  std::string html_page(const std::string &title, const std::string &body)
  {
    return std::string("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n") +
           rundir::html_generator_tag + "\n"
           "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
           html_escape(title) + "</title>\n<style>" + style_sheet + "</style>\n</head>\n<body>\n" +
           body + "</body>\n</html>\n";
  }

  std::string verdict_badge(const bool pass, const std::string &text)
  {
    return std::string("<span class=\"") + (pass ? "pass" : "fail") + "\">" + html_escape(text) +
           "</span>";
  }
} // namespace swellcheck::reports
