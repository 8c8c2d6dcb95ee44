// player.html: one self-contained page (no network) that replays a run on a <canvas>.
#include <string>

#include "centibug/output.h"
#include "output/player_assets.h"
#include "output/player_data.h"
#include "output/render_common.h"

namespace centibug {
namespace {

/// JSON that is safe inside a <script> element: "</" would end the element early and
/// "<!--" switches the HTML parser into a script-escape state. Both only occur inside JSON
/// strings, where the replacements mean the same characters.
std::string ScriptSafeJson(const nlohmann::json& data) {
  const std::string json = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(json.size() + 64);
  for (std::size_t i = 0; i < json.size(); ++i) {
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else if (json[i] == '<' && json.compare(i, 4, "<!--") == 0) {
      out += "\\u003c";
    } else {
      out += json[i];
    }
  }
  return out;
}

}  // namespace

std::string PlayerHtml(const ScenarioDef& scenario, const World& world, const Trace& trace,
                       const Metrics& metrics) {
  const nlohmann::json data = output_detail::PlayerData(scenario, world, trace, metrics);
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>centibug: " + output_detail::XmlEscape(scenario.name) + "</title>\n";
  html += "<script>";
  html += output_detail::PlayerErrorScript();
  html += "</script>\n<style>";
  html += output_detail::PlayerCss();
  html += "</style>\n</head>\n<body>";
  html += output_detail::PlayerBody();
  html += "<script type=\"application/json\" id=\"run-data\">";
  html += ScriptSafeJson(data);
  html += "</script>\n<script>";
  html += output_detail::PlayerScript();
  html += "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace centibug
