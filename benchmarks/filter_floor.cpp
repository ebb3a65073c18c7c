// The floor under soil-sinkage's filter mode (issue "Performance at the limit", item 5): the same
// rows read, split, parsed and checked, and a result row of the same shape formatted and written,
// through the same reader, formatter and stream settings as the tool — everything but the contact
// solve. run_benchmarks.py reports the filter mode's rate against this one's.
//
//   dutycycle_filter_floor < rows.csv > /dev/null     (columns as soil-sinkage --from takes them)
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/catalog_path.hpp"
#include "dutycycle/io/csv_reader.hpp"
#include "dutycycle/io/json_document.hpp"
#include "dutycycle/usecases/contact_case.hpp"
#include "dutycycle/usecases/contact_report.hpp"

int main() {
  using namespace dutycycle;
  std::ios::sync_with_stdio(false);  // as tool_main
  try {
    const ContactCase base =
        solve_contact_case(read_json_document(resolve_catalog("fertile-loam", "soils")),
                           read_json_document(resolve_catalog("t4-75-4rm", "tractors")), {});
    CsvReader reader(std::cin, "<stdin>");
    const auto& header = reader.read_header();
    int wheel_load_column = -1;
    std::vector<std::pair<int, std::string>> soil_columns;
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == "wheel_load_N")
        wheel_load_column = static_cast<int>(i);
      else
        soil_columns.emplace_back(static_cast<int>(i), header[i]);
    std::cout << contact_csv_header();
    reader.on_wait([] { std::cout.flush(); });
    std::vector<std::string> fields;
    Soil soil = base.soil;
    while (reader.next(fields)) {
      const std::string where = reader.where();
      for (const auto& [index, key] : soil_columns)
        set_soil_parameter(soil, key, reader.number(fields, index));
      check_soil(soil, where);
      const double W =
          wheel_load_column >= 0 ? reader.number(fields, wheel_load_column) : base.contact.wheel_load_N;
      // A result of the same magnitudes and digits, scaled with the row's load instead of solved.
      const double scale = W / base.contact.wheel_load_N;
      TyreContact contact = base.tyre_contact;
      ContactSolution& c = contact.rigid;
      TorqueTerms t = base.terms;
      c.wheel_load_N = W;
      c.theta_s_rad *= scale;
      c.sinkage_m *= scale;
      c.contact_length_m *= scale;
      c.pressure_coefficient_Pa *= scale;
      c.peak_pressure_Pa *= scale;
      t.shear_Nm *= scale;
      t.bulldozing_Nm *= scale;
      t.lift_amplitude_Nm *= scale;
      std::cout << contact_csv_row(contact, t);
    }
    std::cout.flush();
    return std::cout ? 0 : 74;
  } catch (const Error& e) {
    std::cerr << "dutycycle_filter_floor: " << e.what() << '\n';
    return static_cast<int>(e.code());
  }
}
