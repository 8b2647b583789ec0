#include "hil/config/table_delay_file.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace moth::hil::config {
namespace {

std::string number_text(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.12g", v);
  return buffer;
}

}  // namespace

TableDelayRecord read_table_delay(Map& root) {
  TableDelayRecord record;
  record.xy_delay_s = root.number("xy_delay_s", Range::closed(0.0, 1.0));
  record.hexa_delay_s = root.number("hexa_delay_s", Range::closed(0.0, 1.0));
  record.identified_by = root.string_or("identified_by", record.identified_by);
  record.xy_fit_percent = root.number_or("xy_fit_percent", record.xy_fit_percent, Range::any());
  record.hexa_fit_percent =
      root.number_or("hexa_fit_percent", record.hexa_fit_percent, Range::any());
  record.rig_backend = root.string_or("rig_backend", record.rig_backend);
  record.rig_hash = root.string_or("rig_hash", record.rig_hash);
  if (auto rig = root.list_if("rig")) {
    for (std::size_t i = 0; i < rig->size(); ++i) record.rig.push_back(rig->string_at(i));
  }
  return record;
}

TableDelayRecord read_table_delay_file(const std::string& path) {
  Document doc = Document::load(path);
  Map root = doc.root();
  const TableDelayRecord record = read_table_delay(root);
  root.done();
  doc.throw_if_errors();
  return record;
}

void write_table_delay_file(const std::string& path, const TableDelayRecord& record) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the identified table delay");
  out << "# Response delay of the tables, identified by the table-delay calibration\n"
      << "# (kind table_calibration; see plant/rig/README.md). Written by the calibration run,\n"
      << "# read by the HIL scenarios through compensation.delay_from. Low-frequency delay:\n"
      << "# transport + lag (s). xy: the X-Y table (x, y); hexa: the HEXA (z, roll, pitch, yaw).\n"
      << "xy_delay_s: " << number_text(record.xy_delay_s) << "\n"
      << "hexa_delay_s: " << number_text(record.hexa_delay_s) << "\n"
      << "identified_by: \"" << record.identified_by << "\"\n"
      << "xy_fit_percent: " << number_text(record.xy_fit_percent) << "\n"
      << "hexa_fit_percent: " << number_text(record.hexa_fit_percent) << "\n";
  if (!record.rig_hash.empty()) {
    out << "# The rig it was identified on (a run on another rig is warned: hil/space/README.md).\n"
        << "rig_backend: \"" << record.rig_backend << "\"\n"
        << "rig_hash: \"" << record.rig_hash << "\"\n"
        << "rig:\n";
    for (const std::string& entry : record.rig) out << "  - \"" << entry << "\"\n";
  }
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace moth::hil::config
