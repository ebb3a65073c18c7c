#include <catch2/catch.hpp>

#include <sstream>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/number_format.hpp"
#include "dutycycle/io/csv_reader.hpp"

using namespace dutycycle;

TEST_CASE("CSV reader: BOM, CRLF, comments, blank lines", "[csv]") {
  std::istringstream in("\xEF\xBB\xBFwheel_load_N, n\r\n# comment\r\n\r\n100,0.5\r\n200 , 0.7\n");
  CsvReader reader(in, "test");
  const auto& header = reader.read_header();
  REQUIRE(header.size() == 2);
  CHECK(header[0] == "wheel_load_N");
  CHECK(header[1] == "n");
  std::vector<std::string> fields;
  REQUIRE(reader.next(fields));
  CHECK(reader.number(fields, 0) == 100.0);
  CHECK(reader.line_number() == 4);
  REQUIRE(reader.next(fields));
  CHECK(reader.number(fields, 1) == 0.7);
  CHECK_FALSE(reader.next(fields));
}

TEST_CASE("CSV reader errors name the line", "[csv][errors]") {
  std::vector<std::string> fields;
  {
    std::istringstream in("a,b\n1\n");
    CsvReader reader(in, "in.csv");
    reader.read_header();
    CHECK_THROWS_WITH(reader.next(fields), Catch::Contains("in.csv:2: 1 fields, expected 2"));
  }
  for (const char* bad : {"nan", "inf", "-inf", "1.5x", "0x10", "1e999", "."}) {
    std::istringstream in(std::string("a\n") + bad + "\n");
    CsvReader reader(in, "in.csv");
    reader.read_header();
    REQUIRE(reader.next(fields));
    CHECK_THROWS_WITH(reader.number(fields, 0), Catch::Contains("in.csv:2: column a"));
  }
  {
    std::istringstream in("a,a\n");
    CsvReader reader(in, "in.csv");
    CHECK_THROWS_WITH(reader.read_header(), Catch::Contains("appears twice"));
  }
  {
    std::istringstream in("");
    CsvReader reader(in, "in.csv");
    CHECK_THROWS_WITH(reader.read_header(), Catch::Contains("empty input"));
  }
  {
    std::istringstream in("a\n" + std::string(5000, '1') + "\n");
    CsvReader reader(in, "in.csv", 4096);
    reader.read_header();
    CHECK_THROWS_WITH(reader.next(fields), Catch::Contains("in.csv:2: line longer than 4096 bytes"));
  }
}

TEST_CASE("numbers parse and print without the locale", "[csv][format]") {
  double v = 0;
  CHECK(parse_finite_double("+1.5e3", v));
  CHECK(v == 1500.0);
  CHECK_FALSE(parse_finite_double("1,5", v));
  CHECK_FALSE(parse_finite_double("NaN", v));
  CHECK(format_fixed(-0.0000001, 3) == "0.000");
  CHECK(format_fixed(2.5, 2) == "2.50");
  CHECK(format_fixed(-1.25, 1) == "-1.2");  // round-half-even on the binary value 1.25
}

TEST_CASE("one number grammar: a single sign, digits, a point, an exponent", "[csv][format]") {
  for (const char* number : {"0", "-1", "+1", "1.", ".5", "-.5", "1e3", "1E-3", "+2.5e+10", "007"})
    CHECK(is_decimal_number(number));
  for (const char* not_number :
       {"",    "+",  "-",   ".",  "+-10",  "-+10", "--10", "++1", "0x10",  "inf", "-inf",
        "nan", "1e", "1e+", "e3", "1.2.3", "1,5",  " 1",   "1 ",  "1_000", "١"})
    CHECK_FALSE(is_decimal_number(not_number));
  double value = 0.0;
  CHECK_FALSE(parse_finite_double("+-10", value));   // from_chars alone, after a '+', read -10
  CHECK_FALSE(parse_finite_double("1e400", value));  // the grammar's, but not finite
  REQUIRE(parse_finite_double("+12.5e-1", value));
  CHECK(value == 1.25);
}

TEST_CASE("CSV reader: the delimiter from the header line", "[csv]") {
  std::vector<std::string> fields;
  const auto first_row = [&](const std::string& text, CsvDialect expected) {
    std::istringstream in(text);
    CsvReader reader(in, "log.csv");
    CHECK(reader.read_header().size() == 2);
    CHECK(reader.dialect() == expected);
    REQUIRE(reader.next(fields));
    return std::pair{reader.number(fields, 0), reader.number(fields, 1)};
  };
  CHECK(first_row("t_s,angle\n0.5,-2.25\n", CsvDialect::comma) == std::pair{0.5, -2.25});
  CHECK(first_row("t_s,\tangle\n0.5,\t-2.25\n", CsvDialect::comma) ==
        std::pair{0.5, -2.25});  // tabs as spaces
  CHECK(first_row("t_s\tangle\n0.5\t-2.25\n", CsvDialect::tab) == std::pair{0.5, -2.25});
  CHECK(first_row("t_s;angle\r\n0,5;-2,25\r\n", CsvDialect::semicolon_decimal_comma) ==
        std::pair{0.5, -2.25});
  CHECK(std::string(to_string(CsvDialect::semicolon_decimal_comma)) == "semicolon-decimal-comma");
  for (const char* header : {"t_s|angle\n", "t_s angle\n", "t_s\tangle;v\n"}) {
    std::istringstream in(header);
    CsvReader reader(in, "log.csv");
    CHECK_THROWS_WITH(reader.read_header(), Catch::Contains("log.csv:1: the header line is"));
  }
  std::istringstream point("t_s;angle\n0.5;1\n");  // a '.' where ',' is the decimal separator
  CsvReader reader(point, "log.csv");
  reader.read_header();
  REQUIRE(reader.next(fields));
  CHECK_THROWS_WITH(reader.number(fields, 0), Catch::Contains("decimal comma"));
}
