#include <deal.II/base/utilities.h>

#include <rockcut/discrepancy/observations.h>
#include <rockcut/parameters/input_error.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>

namespace rockcut
{
  namespace discrepancy
  {
    namespace
    {
      /** The rows of a CSV file (comment lines '#' and blank lines skipped)
       * with their line numbers. */
      std::vector<std::pair<unsigned int, std::vector<std::string>>>
      read_rows(const std::string &filename, const std::string &entry)
      {
        std::ifstream in(filename);
        if (!in)
          throw InputError(entry + ": cannot read '" + filename + "'");
        std::vector<std::pair<unsigned int, std::vector<std::string>>> rows;
        std::string                                                    line;
        for (unsigned int number = 1; std::getline(in, line); ++number)
          {
            line = dealii::Utilities::trim(line);
            if (line.empty() || line[0] == '#')
              continue;
            // Split at every comma, keeping empty cells (also trailing
            // ones, which split_string_list drops).
            std::vector<std::string> cells(1);
            for (const char c : line)
              if (c == ',')
                cells.emplace_back();
              else
                cells.back() += c;
            for (auto &cell : cells)
              cell = dealii::Utilities::trim(cell);
            rows.emplace_back(number, cells);
          }
        if (rows.empty())
          throw InputError(entry + ": '" + filename + "' has no header");
        return rows;
      }

      /** Column index of each required header name. */
      std::map<std::string, unsigned int>
      columns(const std::vector<std::string> &header,
              const std::vector<std::string> &required,
              const std::string              &where)
      {
        std::map<std::string, unsigned int> index;
        for (unsigned int i = 0; i < header.size(); ++i)
          index[header[i]] = i;
        for (const std::string &name : required)
          if (index.find(name) == index.end())
            throw InputError(where + ": the header lacks the column '" + name +
                             "'");
        return index;
      }

      /**
       * "entry ('file', line n)" of row @p r, after checking that it has
       * as many cells as the header.
       */
      std::string
      checked_row(
        const std::string &entry,
        const std::string &filename,
        const std::vector<std::pair<unsigned int, std::vector<std::string>>>
                          &rows,
        const unsigned int r)
      {
        const std::string where = entry + " ('" + filename + "', line " +
                                  std::to_string(rows[r].first) + ")";
        if (rows[r].second.size() != rows.front().second.size())
          throw InputError(
            where + ": the row has " + std::to_string(rows[r].second.size()) +
            " cells, the header " + std::to_string(rows.front().second.size()));
        return where;
      }

      double
      number(const std::string &text, const std::string &where)
      {
        try
          {
            std::size_t  used  = 0;
            const double value = std::stod(text, &used);
            if (used == text.size() && std::isfinite(value))
              return value;
          }
        catch (const std::exception &)
          {}
        throw InputError(where + ": '" + text + "' is not a number");
      }

      /** SI factor of a unit of observations.csv. */
      double
      unit_factor(const std::string &unit, const std::string &where)
      {
        static const std::map<std::string, double> factors = {{"Pa", 1},
                                                              {"kPa", 1e3},
                                                              {"MPa", 1e6},
                                                              {"GPa", 1e9},
                                                              {"N", 1},
                                                              {"kN", 1e3},
                                                              {"1", 1}};
        const auto                                 found   = factors.find(unit);
        if (found == factors.end())
          throw InputError(where + ": unit '" + unit +
                           "' is not one of Pa, kPa, MPa, GPa, N, kN, 1");
        return found->second;
      }

      /**
       * The number in column @p name of @p cells times @p factor, NaN if
       * the column is absent or the cell empty.
       */
      double
      optional_number(const std::vector<std::string>            &cells,
                      const std::map<std::string, unsigned int> &index,
                      const std::string                         &name,
                      const double                               factor,
                      const std::string                         &where)
      {
        const auto found = index.find(name);
        if (found == index.end() || cells[found->second].empty())
          return std::numeric_limits<double>::quiet_NaN();
        return factor * number(cells[found->second], where);
      }
    } // namespace

    bool
    is_cutting_channel(const std::string &channel)
    {
      return channel == "cutting_force" || channel == "normal_force";
    }

    std::vector<TestSpecification>
    read_tests(const std::string &filename, const std::string &entry)
    {
      const auto rows = read_rows(filename, entry);
      const auto index =
        columns(rows.front().second,
                {"test_id", "kind", "confinement_Pa", "strain_rate_per_s"},
                entry + " ('" + filename + "')");
      std::vector<TestSpecification> tests;
      std::set<std::string>          ids;
      for (unsigned int r = 1; r < rows.size(); ++r)
        {
          const auto       &cells = rows[r].second;
          const std::string where = checked_row(entry, filename, rows, r);
          TestSpecification test;
          test.id = cells[index.at("test_id")];
          if (!ids.insert(test.id).second)
            throw InputError(where + ": test_id '" + test.id +
                             "' appears twice");
          const std::string kind = cells[index.at("kind")];
          if (kind != "triaxial" && kind != "cutting")
            throw InputError(where + ": kind '" + kind +
                             "' is not 'triaxial' or 'cutting'");
          test.kind =
            kind == "cutting" ? TestKind::cutting : TestKind::triaxial;
          test.back_rake =
            optional_number(cells, index, "back_rake_deg", M_PI / 180, where);
          test.chamfer = optional_number(cells, index, "chamfer_m", 1, where);
          test.depth_of_cut =
            optional_number(cells, index, "depth_of_cut_m", 1, where);
          if (test.back_rake < 0 || test.back_rake >= M_PI / 2 ||
              test.chamfer < 0 || test.depth_of_cut <= 0)
            throw InputError(where + ": back_rake_deg must be in [0, 90), "
                                     "chamfer_m >= 0 and depth_of_cut_m > 0");
          test.confinement = number(cells[index.at("confinement_Pa")], where);
          test.strain_rate =
            number(cells[index.at("strain_rate_per_s")], where);
          if (test.confinement < 0 || test.strain_rate <= 0)
            throw InputError(where + ": confinement_Pa must be >= 0 and "
                                     "strain_rate_per_s > 0");
          tests.push_back(test);
        }
      if (tests.empty())
        throw InputError(entry + ": '" + filename + "' lists no test");
      return tests;
    }

    void
    write_tests(const std::string                    &filename,
                const std::vector<TestSpecification> &tests)
    {
      std::ofstream out(filename);
      out << "test_id,kind,confinement_Pa,strain_rate_per_s,back_rake_deg,"
             "chamfer_m,depth_of_cut_m\n"
          << std::setprecision(12);
      const auto cell = [&out](const double value, const double factor) {
        out << ',';
        if (std::isfinite(value))
          out << value * factor;
      };
      for (const auto &t : tests)
        {
          out << t.id << ','
              << (t.kind == TestKind::triaxial ? "triaxial" : "cutting") << ','
              << t.confinement << ',' << t.strain_rate;
          cell(t.back_rake, 180 / M_PI);
          cell(t.chamfer, 1);
          cell(t.depth_of_cut, 1);
          out << '\n';
        }
    }

    std::vector<ObservationInfo>
    read_observations(const std::string                    &filename,
                      const std::vector<TestSpecification> &tests,
                      const std::string                    &entry)
    {
      const auto rows = read_rows(filename, entry);
      const auto index =
        columns(rows.front().second,
                {"test_id", "channel", "x", "y", "unit", "sigma", "block"},
                entry + " ('" + filename + "')");
      std::map<std::string, TestKind> kinds;
      for (const auto &t : tests)
        kinds[t.id] = t.kind;
      const std::set<std::string>  blocks = {"pre-peak",
                                             "peak",
                                             "post-peak",
                                             "steady"};
      std::vector<ObservationInfo> observations;
      for (unsigned int r = 1; r < rows.size(); ++r)
        {
          const auto       &cells = rows[r].second;
          const std::string where = checked_row(entry, filename, rows, r);
          ObservationInfo   o;
          o.test_id = cells[index.at("test_id")];
          o.channel = cells[index.at("channel")];
          o.block   = cells[index.at("block")];
          if (kinds.count(o.test_id) == 0)
            throw InputError(where + ": test_id '" + o.test_id +
                             "' is not in the tests file");
          const bool cutting = kinds.at(o.test_id) == TestKind::cutting;
          if (cutting && !is_cutting_channel(o.channel))
            throw InputError(where + ": channel '" + o.channel +
                             "' of a cutting test is not cutting_force or "
                             "normal_force");
          if (!cutting && o.channel != "deviatoric_stress" &&
              o.channel != "volumetric_strain")
            throw InputError(where + ": channel '" + o.channel +
                             "' of a triaxial test is not deviatoric_stress "
                             "or volumetric_strain");
          if (blocks.count(o.block) == 0)
            throw InputError(where + ": block '" + o.block +
                             "' is not pre-peak, peak, post-peak or steady");
          const double factor = unit_factor(cells[index.at("unit")], where);
          o.x                 = number(cells[index.at("x")], where);
          o.value             = number(cells[index.at("y")], where) * factor;
          o.sigma = number(cells[index.at("sigma")], where) * factor;
          if (!(o.sigma > 0))
            throw InputError(where + ": sigma must be positive (it is the "
                                     "1-sigma uncertainty of y)");
          observations.push_back(o);
        }
      if (observations.empty())
        throw InputError(entry + ": '" + filename + "' holds no observation");
      return observations;
    }

    void
    write_observations(const std::string                  &filename,
                       const std::vector<ObservationInfo> &observations)
    {
      std::ofstream out(filename);
      out << "test_id,channel,x,y,unit,sigma,block\n" << std::setprecision(12);
      for (const auto &o : observations)
        out << o.test_id << ',' << o.channel << ',' << o.x << ',' << o.value
            << ','
            << (o.channel == "deviatoric_stress" ? "Pa" :
                is_cutting_channel(o.channel)    ? "N" :
                                                   "1")
            << ',' << o.sigma << ',' << o.block << '\n';
    }
  } // namespace discrepancy
} // namespace rockcut
