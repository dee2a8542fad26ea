#pragma once
// Numeric CSV tables (paths, recorded trajectories): comma or whitespace separated, an optional
// header row of names, '#' comments. Errors name the file and line.
#include <string>
#include <vector>

namespace pcavr {

struct CsvTable {
  std::vector<std::string> header;          // empty when the file has none
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // index in header, or -1
};

// Reads a numeric table; every row must have `min_columns` or more values, all finite.
CsvTable read_numeric_csv(const std::string& path, std::size_t min_columns);
// The same, from the text of a table; `name` stands for the file in messages.
CsvTable parse_numeric_csv(const std::string& text, const std::string& name, std::size_t min_columns);

}  // namespace pcavr
