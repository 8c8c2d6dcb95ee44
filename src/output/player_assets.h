// The fixed parts of player.html: style sheet, page body and script. No network resources:
// the page must work from a file:// URL on a machine without internet access.
#pragma once

#include <string>
#include <string_view>

namespace centibug::output_detail {

std::string_view PlayerCss();
/// A first script in <head>: counts script errors and console.error calls into
/// <html data-errors="N">, for headless checks (runs before, and so sees, PlayerScript).
std::string_view PlayerErrorScript();
/// Markup between <body> and the data / script tags, with the legend filled in.
std::string PlayerBody();
/// The same with an @LEGEND@ placeholder.
std::string_view PlayerBodyTemplate();
/// Reads the JSON from <script type="application/json" id="run-data">.
std::string_view PlayerScript();

}  // namespace centibug::output_detail
