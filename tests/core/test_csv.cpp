#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/csv.hpp"
#include "core/error.hpp"

namespace pcavr {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("pcavr_csv_" + std::to_string(::getpid()) + name);
  std::ofstream(p) << text;
  return p.string();
}

TEST(Csv, ReadsHeaderCommentsAndRows) {
  const auto p = write_temp("a.csv", "# comment\nt,x,y,z\n0,1,2,3\n\n0.5, 4, 5, 6 # trailing\n");
  const CsvTable t = read_numeric_csv(p, 4);
  EXPECT_EQ(t.header, (std::vector<std::string>{"t", "x", "y", "z"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1], (std::vector<double>{0.5, 4, 5, 6}));
  EXPECT_EQ(t.column("y"), 2);
  std::filesystem::remove(p);
}

TEST(Csv, BadRowsNameTheLine) {
  const auto p = write_temp("b.csv", "t,x,y,z\n0,1,2,3\n1,2,oops,4\n");
  try {
    read_numeric_csv(p, 4);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
  }
  const auto q = write_temp("c.csv", "0,1,2\n");
  EXPECT_THROW(read_numeric_csv(q, 4), InputError);
  const auto r = write_temp("d.csv", "0,1,nan,3\n");
  EXPECT_THROW(read_numeric_csv(r, 4), InputError);
  for (const auto& f : {p, q, r}) std::filesystem::remove(f);
}

}  // namespace
}  // namespace pcavr
