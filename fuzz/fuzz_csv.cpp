// libFuzzer target: the CSV reader of `ddt fit` (header, then one finite number per column a row).
// On success every value is finite and every row has one value per column.
#include "csv.h"
#include "fuzz_input_file.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ddt_fuzz::write_input(data, size, "csv");
  try {
    ddt::Csv_reader csv(path);
    ddt_fuzz::require(!csv.columns().empty(), "an accepted header has no columns");
    std::vector<double> row;
    while (csv.next_row(row)) {
      ddt_fuzz::require(row.size() == csv.columns().size(), "a row does not match the header");
      for (double v : row)
        ddt_fuzz::require(std::isfinite(v), "an accepted value is not finite");
    }
  } catch (const ddt::Input_error& e) {
    ddt_fuzz::check_message(e);
  }
  return 0;
}
