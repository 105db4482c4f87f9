#include "app/io/path_writer.h"

#include "app/io/report_json.h"

namespace clm {

nlohmann::json path_json(const Path& path) {
  nlohmann::json pieces = nlohmann::json::array();
  for (const auto& piece : path.pieces()) {
    if (const auto* line = std::get_if<LinePiece>(&piece)) {
      pieces.push_back({{"line", exact_json(line->length)}});
    } else {
      const auto& arc = std::get<ArcPiece>(piece);
      pieces.push_back({{"arc",
                         {{"radius", exact_json(arc.radius)},
                          {"turn", arc.turn == Turn::left ? "left" : "right"},
                          {"tan_half", exact_json(arc.tan_half)}}}});
    }
  }
  return {{"start", point_json(path.start_frame().point)},
          {"heading", point_json(path.start_frame().tangent)},
          {"pieces", pieces}};
}

}  // namespace clm
