#include "hil/config/compensation_reader.h"

#include "hil/config/table_delay_file.h"

namespace moth::hil::config {

control::DelayCompensationModel read_compensation(Map& map, const Document& doc,
                                                  DelayFileRead* delay_file) {
  control::DelayCompensationModel model;
  model.enabled = map.choice("mode", {"off", "predict"}) == "predict";
  const bool has_number = map.has("delay_s");
  const bool has_file = map.has("delay_from");
  if (has_number && has_file) {
    map.where("delay_from").error("give either delay_s or delay_from, not both");
  }
  if (has_file) {
    const Where at = map.where("delay_from");
    const std::string written = map.string("delay_from");
    std::optional<Document> file;
    if (!written.empty()) file = doc.include(written, at);
    if (file) {
      Map root = file->root();
      const TableDelayRecord record = read_table_delay(root);
      root.done();
      model.delay_s = record.xy_delay_s;
      model.hexa_delay_s = record.hexa_delay_s;
      if (delay_file != nullptr) *delay_file = DelayFileRead{true, doc.resolve(written), record};
    }
  }
  const Range delay = Range::closed(0.0, 1.0);
  model.delay_s = map.number_or("delay_s", model.delay_s, delay);
  model.hexa_delay_s = map.number_or("hexa_delay_s", model.hexa_delay_s, delay);
  model.prediction_step_s =
      map.number_or("prediction_step_s", model.prediction_step_s, Range::closed(1e-5, 0.1));
  if (model.enabled && !has_number && !has_file) {
    map.missing("delay_s",
                "mode predict needs the delay: delay_s (seconds) or delay_from (a file written "
                "by the table-delay calibration)");
  }
  return model;
}

}  // namespace moth::hil::config
