// libFuzzer target: the `--triangles` reader of `ddt fit`. The first byte is the number of data
// rows (1 to 256); the rest is the file. On success every index is below the row count and no
// triangle repeats a vertex.
#include "fuzz_input_file.h"
#include "triangles.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0)
    return 0;
  const std::size_t rows = std::size_t(data[0]) + 1;
  const std::string path = ddt_fuzz::write_input(data + 1, size - 1, "txt");
  try {
    const ddt::Triangle_list list = ddt::read_triangles(path, rows);
    ddt_fuzz::require(!list.triangles.empty(), "an accepted list has no triangles");
    ddt_fuzz::require(list.lines.size() == list.triangles.size(), "a triangle has no line");
    for (const ddt::Triangle& t : list.triangles) {
      ddt_fuzz::require(t[0] < rows && t[1] < rows && t[2] < rows, "an index is out of range");
      ddt_fuzz::require(t[0] != t[1] && t[1] != t[2] && t[0] != t[2], "a repeated vertex");
    }
  } catch (const ddt::Input_error& e) {
    ddt_fuzz::check_message(e);
  }
  return 0;
}
