// libFuzzer target: the CSV reader of `ddt fit` (header, then one finite number per column a row),
// each input read three ways: as a .csv (a header is required), as a .xyz point file (the header
// may be left out) and with the columns named by the caller (--columns). On success every value
// is finite and every row has one value per column.
#include "csv.h"
#include "fuzz_input_file.h"

#include <cmath>

namespace {

void read_all(const std::string& path, const std::vector<std::string>& names) {
  try {
    ddt::Csv_reader csv(path, names);
    ddt_fuzz::require(!csv.columns().empty(), "an accepted header has no columns");
    ddt_fuzz::require(names.empty() || csv.columns().size() == names.size(),
                      "the named columns are not those given");
    std::vector<double> row;
    while (csv.next_row(row)) {
      ddt_fuzz::require(row.size() == csv.columns().size(), "a row does not match the header");
      for (double v : row)
        ddt_fuzz::require(std::isfinite(v), "an accepted value is not finite");
    }
  } catch (const ddt::Input_error& e) {
    ddt_fuzz::check_message(e);
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  read_all(ddt_fuzz::write_input(data, size, "csv"), {});
  read_all(ddt_fuzz::write_input(data, size, "xyz"), {});
  read_all(ddt_fuzz::write_input(data, size, "csv"), {"x", "y", "f"});
  return 0;
}
