#include "core/csv.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace pcavr {

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',' || c == ' ' || c == '\t' || c == ';' || c == '\r') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool parse_double(const std::string& s, double* out) {
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && end != s.c_str();
}

CsvTable read_csv_stream(std::istream& in, const std::string& path, std::size_t min_columns) {
  CsvTable table;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    const auto fields = split_fields(line);
    if (fields.empty()) continue;
    std::vector<double> row;
    bool numeric = true;
    for (const auto& f : fields) {
      double v = 0;
      if (!parse_double(f, &v)) {
        numeric = false;
        break;
      }
      row.push_back(v);
    }
    if (!numeric) {
      if (table.rows.empty() && table.header.empty()) {
        table.header = fields;
        continue;
      }
      throw InputError(path + ":" + std::to_string(lineno) + ": expected numbers, got '" + line + "'");
    }
    if (row.size() < min_columns)
      throw InputError(path + ":" + std::to_string(lineno) + ": expected at least " + std::to_string(min_columns) +
                       " values, got " + std::to_string(row.size()));
    for (double v : row)
      if (!std::isfinite(v)) throw InputError(path + ":" + std::to_string(lineno) + ": value is not finite");
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace

CsvTable read_numeric_csv(const std::string& path, std::size_t min_columns) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": file not found or unreadable");
  return read_csv_stream(in, path, min_columns);
}

CsvTable parse_numeric_csv(const std::string& text, const std::string& name, std::size_t min_columns) {
  std::istringstream in(text);
  return read_csv_stream(in, name, min_columns);
}

}  // namespace pcavr
