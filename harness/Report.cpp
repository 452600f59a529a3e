// Report: see Report.hpp.
#include "harness/Report.hpp"

#include "harness/Output.hpp"
#include "harness/OutputH5.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <sstream>

namespace harness {

namespace fs = std::filesystem;

std::string formatNumber(double v) {
  if (std::isnan(v))
    return "NaN";
  if (std::isinf(v))
    return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.4g}", v);
}

std::string base64Encode(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += table[(n >> 6) & 63];
    out += table[n & 63];
  }
  if (i < bytes.size()) {
    unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size())
      n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

SuiteResult mergeSuiteResults(const std::string& name, const std::vector<SuiteResult>& parts) {
  SuiteResult merged;
  merged.suite = name;
  for (const auto& p : parts) {
    merged.cases.insert(merged.cases.end(), p.cases.begin(), p.cases.end());
    merged.plots.insert(merged.plots.end(), p.plots.begin(), p.plots.end());
    merged.datasets.insert(merged.datasets.end(), p.datasets.begin(), p.datasets.end());
    merged.markdown += "## " + p.suite + "\n\n" + p.markdown + "\n\n";
  }
  return merged;
}

namespace {

std::string utcNow() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buffer;
}

std::string cell(std::string s) {
  for (std::size_t at = s.find('|'); at != std::string::npos; at = s.find('|', at + 2))
    s.replace(at, 1, "\\|");
  return s;
}

std::string metricsText(const CaseResult& c) {
  std::string s;
  std::size_t shown = 0;
  for (const auto& [k, v] : c.metrics) {
    if (shown++ == 6) {
      s += fmt::format(", … ({} more)", c.metrics.size() - 6);
      break;
    }
    s += (s.empty() ? "" : ", ") + k + " = " + formatNumber(v);
  }
  return s;
}

std::string escapeHtml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

std::string readBinary(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Inline markdown: `code`, **bold**, ![alt](png) (embedded from imageDir), [text](link) shown as text.
std::string inlineHtml(const std::string& text, const fs::path& imageDir) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] == '`') {
      const std::size_t end = text.find('`', i + 1);
      if (end != std::string::npos) {
        out += "<code>" + escapeHtml(text.substr(i + 1, end - i - 1)) + "</code>";
        i = end + 1;
        continue;
      }
    }
    if (text.compare(i, 2, "**") == 0) {
      const std::size_t end = text.find("**", i + 2);
      if (end != std::string::npos) {
        out += "<strong>" + inlineHtml(text.substr(i + 2, end - i - 2), imageDir) + "</strong>";
        i = end + 2;
        continue;
      }
    }
    if (text.compare(i, 2, "![") == 0) {
      const std::size_t close = text.find("](", i);
      const std::size_t end = close == std::string::npos ? close : text.find(')', close);
      if (end != std::string::npos) {
        const std::string alt = text.substr(i + 2, close - i - 2);
        const std::string file = text.substr(close + 2, end - close - 2);
        const fs::path path = imageDir / file;
        if (file.find("://") == std::string::npos && fs::exists(path))
          out += "<img alt=\"" + escapeHtml(alt) + "\" src=\"data:image/png;base64," +
                 base64Encode(readBinary(path)) + "\">";
        else
          out += "<em>[image " + escapeHtml(file) + " missing]</em>";
        i = end + 1;
        continue;
      }
    }
    if (text[i] == '[') {
      const std::size_t close = text.find("](", i);
      const std::size_t end = close == std::string::npos ? close : text.find(')', close);
      if (end != std::string::npos) {
        out += inlineHtml(text.substr(i + 1, close - i - 1), imageDir) + " (<code>" +
               escapeHtml(text.substr(close + 2, end - close - 2)) + "</code>)";
        i = end + 1;
        continue;
      }
    }
    out += escapeHtml(std::string(1, text[i]));
    ++i;
  }
  return out;
}

std::vector<std::string> splitRow(const std::string& line) {
  std::vector<std::string> cells;
  std::string current;
  std::string s = line;
  if (!s.empty() && s.front() == '|')
    s.erase(0, 1);
  if (!s.empty() && s.back() == '|')
    s.pop_back();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '|') {
      current += '|';
      ++i;
    } else if (s[i] == '|') {
      cells.push_back(current);
      current.clear();
    } else {
      current += s[i];
    }
  }
  cells.push_back(current);
  for (auto& c : cells) {
    const auto b = c.find_first_not_of(' ');
    const auto e = c.find_last_not_of(' ');
    c = b == std::string::npos ? "" : c.substr(b, e - b + 1);
  }
  return cells;
}

const char* kCss =
    R"(body{font-family:system-ui,-apple-system,"Segoe UI",sans-serif;max-width:72rem;margin:2rem auto;padding:0 1rem;color:#1d2733;line-height:1.45}
h1{border-bottom:2px solid #3b6ea5;padding-bottom:.3rem}h2{border-bottom:1px solid #c8d3df;padding-bottom:.2rem;margin-top:2rem}
table{border-collapse:collapse;margin:1rem 0;font-size:.9rem}th,td{border:1px solid #c8d3df;padding:.25rem .5rem;text-align:left;vertical-align:top}
th{background:#eef3f8}tr:nth-child(even) td{background:#f8fafc}code{background:#f1f3f5;padding:0 .2rem;border-radius:3px}
pre{background:#f1f3f5;padding:.6rem;overflow-x:auto}img{max-width:100%;border:1px solid #e1e6eb}
td.pass{color:#17692e;font-weight:600}td.fail{color:#b3261e;font-weight:600}figure{margin:1rem 0}figcaption{font-size:.9rem;color:#4a5866})";

} // namespace

std::string reportMarkdown(const SuiteResult& r, const ReportOptions& o) {
  std::size_t passed = 0, failed = 0, informational = 0;
  for (const auto& c : r.cases)
    (c.pass ? (*c.pass ? passed : failed) : informational)++;
  std::string md = fmt::format("# porebench report: suite `{}`{}\n\n", r.suite, o.quick ? " (quick)" : "");
  md += fmt::format("- porebench {} (git {}), {} thread{}, {}\n", porebenchVersion(), gitSha(), o.threads,
                    o.threads == 1 ? "" : "s", utcNow());
  if (!o.commandLine.empty())
    md += "- command: `" + o.commandLine + "`\n";
  md += fmt::format("- {} case{}: **{} pass**, **{} fail**, {} informational\n\n", r.cases.size(),
                    r.cases.size() == 1 ? "" : "s", passed, failed, informational);
  md += "## Summary\n\n"
        "| case | method | metrics | reference | source | tolerance | result | wall (s) |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : r.cases) {
    md += "| " + cell(c.name) + " | " + cell(c.method) + " | " + cell(metricsText(c)) + " | " +
          (c.reference ? formatNumber(c.reference->value) : "—") + " | " +
          cell(c.reference ? c.reference->source : "—") + " | " +
          (c.tolerance ? formatNumber(*c.tolerance) : "—") + " | " +
          (c.pass ? (*c.pass ? "PASS" : "FAIL") : "info") + " | " + formatNumber(c.wall_s) + " |\n";
  }
  md += "\n" + r.markdown + "\n";
  if (!r.plots.empty()) {
    md += "## Plots\n\n";
    for (const auto& p : r.plots) {
      if (p.png.empty())
        md += "*" + p.caption + "*\n\n";
      else
        md += "![" + p.caption + "](" + p.png.generic_string() + ")\n\n" + p.caption + "\n\n";
    }
  }
  return md;
}

std::string markdownToHtml(const std::string& markdown, const fs::path& imageDir, const std::string& title) {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
                     escapeHtml(title) + "</title>\n<style>" + kCss + "</style></head><body>\n";
  std::istringstream in(markdown);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  std::string paragraph;
  auto flush = [&] {
    if (!paragraph.empty())
      html += "<p>" + inlineHtml(paragraph, imageDir) + "</p>\n";
    paragraph.clear();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.rfind("```", 0) == 0) {
      flush();
      html += "<pre><code>";
      for (++i; i < lines.size() && lines[i].rfind("```", 0) != 0; ++i)
        html += escapeHtml(lines[i]) + "\n";
      html += "</code></pre>\n";
    } else if (line.rfind("#", 0) == 0) {
      flush();
      const std::size_t level = std::min<std::size_t>(line.find_first_not_of('#'), 6);
      html += fmt::format("<h{0}>{1}</h{0}>\n", level,
                          inlineHtml(line.substr(line.find_first_not_of("# ")), imageDir));
    } else if (line.rfind("|", 0) == 0) {
      flush();
      html += "<table>\n";
      const auto header = splitRow(line);
      html += "<tr>";
      for (const auto& c : header)
        html += "<th>" + inlineHtml(c, imageDir) + "</th>";
      html += "</tr>\n";
      if (i + 1 < lines.size() && lines[i + 1].find("---") != std::string::npos)
        ++i;
      for (; i + 1 < lines.size() && lines[i + 1].rfind("|", 0) == 0; ++i) {
        html += "<tr>";
        for (const auto& c : splitRow(lines[i + 1])) {
          const char* cls = c == "PASS" ? " class=\"pass\"" : (c == "FAIL" ? " class=\"fail\"" : "");
          html += std::string("<td") + cls + ">" + inlineHtml(c, imageDir) + "</td>";
        }
        html += "</tr>\n";
      }
      html += "</table>\n";
    } else if (line.rfind("- ", 0) == 0 || line.rfind("* ", 0) == 0) {
      flush();
      html += "<ul>\n";
      for (; i < lines.size() && (lines[i].rfind("- ", 0) == 0 || lines[i].rfind("* ", 0) == 0); ++i)
        html += "<li>" + inlineHtml(lines[i].substr(2), imageDir) + "</li>\n";
      --i;
      html += "</ul>\n";
    } else if (line.rfind("![", 0) == 0) {
      flush();
      const std::size_t close = line.find("](");
      html += "<figure>" + inlineHtml(line, imageDir) +
              (close == std::string::npos
                   ? ""
                   : "<figcaption>" + inlineHtml(line.substr(2, close - 2), imageDir) + "</figcaption>") +
              "</figure>\n";
      if (i + 2 < lines.size() && lines[i + 1].empty() && close != std::string::npos &&
          lines[i + 2] == line.substr(2, close - 2))
        i += 2; // the caption line repeated under the image in report.md
    } else if (line.find_first_not_of(' ') == std::string::npos) {
      flush();
    } else {
      paragraph += (paragraph.empty() ? "" : " ") + line;
    }
  }
  flush();
  html += "</body></html>\n";
  return html;
}

void writeReport(const SuiteResult& r, const ReportOptions& o) {
  fs::create_directories(o.outDir);
  writeSummary(o.outDir / "summary.json", SummaryHeader{r.suite, o.threads}, r.cases);
  writeDatasetsFile((o.outDir / "results.h5").string(), r.datasets,
                    {{"porebench_version", porebenchVersion()}, {"git_sha", gitSha()}, {"suite", r.suite}});
  const std::string md = reportMarkdown(r, o);
  writeTextAtomically(o.outDir / "report.md", md);
  writeTextAtomically(o.outDir / "report.html", markdownToHtml(md, o.outDir, "porebench report: " + r.suite));
}

} // namespace harness
