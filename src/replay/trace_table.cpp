#include "evodyn/replay/trace_table.hpp"

#include <sstream>

#include "evodyn/base/number_format.hpp"

namespace evodyn {

std::string table_csv_header(const TraceTable& table) {
  std::string header;
  for (const auto& name : table.names) header += (header.empty() ? "" : ",") + name;
  return header + "\n";
}

std::string table_csv_rows(const TraceTable& table) {
  std::ostringstream csv;
  const std::size_t steps = table.columns.empty() ? 0 : table.columns.front().size();
  for (std::size_t s = 0; s < steps; ++s) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) csv << (c ? "," : "") << format_shortest(table.columns[c][s]);
    csv << '\n';
  }
  return csv.str();
}

}  // namespace evodyn
