// A small stand-in for deal.II's tests.h (not installed by Debian): a log
// file named "output" on rank 0 and checks that print OK/FAIL verdicts.
// A test whose checks fail also exits non-zero, so a reference output can
// never freeze a failure.
#ifndef rockcut_tests_h
#define rockcut_tests_h

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace rockcut_tests
{
  /** The test log: the file "output" written by rank 0 only. */
  class Log
  {
  public:
    Log()
      : root(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      if (root)
        file.open("output");
    }

    /** Write a line. */
    void
    line(const std::string &text)
    {
      if (root)
        file << text << std::endl;
    }

    /** Record a verdict. */
    void
    verdict(const std::string &name,
            const bool         passed,
            const std::string &detail)
    {
      if (!passed)
        ++failures;
      line(name + ": " + (passed ? "OK" : "FAIL " + detail));
    }

    /** Check |value - expected| <= tolerance * |expected| (or absolute if
     * expected is 0). */
    void
    check_relative(const std::string &name,
                   const double       value,
                   const double       expected,
                   const double       tolerance)
    {
      const double       error = expected != 0 ?
                                   std::abs(value - expected) / std::abs(expected) :
                                   std::abs(value);
      std::ostringstream detail;
      detail << std::setprecision(10) << "(value " << value << ", expected "
             << expected << ", relative error " << error << " > " << tolerance
             << ")";
      verdict(name, error <= tolerance && std::isfinite(value), detail.str());
    }

    /** Check value <= bound. */
    void
    check_below(const std::string &name, const double value, const double bound)
    {
      std::ostringstream detail;
      detail << std::setprecision(10) << "(value " << value << " > " << bound
             << ")";
      verdict(name, value <= bound && std::isfinite(value), detail.str());
    }

    /** Check a condition. */
    void
    check(const std::string &name,
          const bool         condition,
          const std::string &detail = "")
    {
      verdict(name, condition, detail);
    }

    /** Exit code: 0 if all checks passed. */
    int
    exit_code() const
    {
      return dealii::Utilities::MPI::max(failures, MPI_COMM_WORLD) == 0 ? 0 : 1;
    }

  private:
    bool          root;
    std::ofstream file;
    unsigned int  failures = 0;
  };

  /** A number with four significant digits for the log. */
  inline std::string
  rounded(const double value)
  {
    std::ostringstream s;
    s << std::setprecision(4) << value;
    return s.str();
  }

  /** The whole content of the text file @p filename ("" if missing). */
  inline std::string
  read_file(const std::string &filename)
  {
    std::ifstream      in(filename);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  /** The rows of a comma-separated file, each split into its cells. */
  inline std::vector<std::vector<std::string>>
  read_csv(const std::string &filename)
  {
    std::vector<std::vector<std::string>> rows;
    std::ifstream                         in(filename);
    std::string                           line;
    while (std::getline(in, line))
      {
        std::vector<std::string> cells;
        std::istringstream       s(line);
        std::string              cell;
        while (std::getline(s, cell, ','))
          cells.push_back(cell);
        rows.push_back(cells);
      }
    return rows;
  }

  /**
   * The small 2D sample of the erosion, floor-strip and release-load tests:
   * 4 mm x 2 mm, coarse cells of 0.25 mm, one groove level around a 0.5 mm
   * depth of cut. Append subsections to change or add entries (a later
   * 'set' of the same entry wins).
   */
  inline std::string
  small_sample_2d()
  {
    return R"(
set Dimension = 2
subsection Rock sample
  set Length = 4 mm
  set Height = 2 mm
  set Width = 1 mm
  set Coarse cell size = 0.25 mm
end
subsection Mesh refinement
  set Groove refinement levels = 1
  set Band depth margin = 0.5 mm
  set Band margin = 0.5 mm
  set Contact refinement levels = 0
end
subsection Cutter
  set Depth of cut = 0.5 mm
  set Initial position = 1 mm
  set Cut length = 1 mm
end
)";
  }

  /**
   * An elastic rock for the contact and erosion tests: E = 50 GPa, nu =
   * 0.25 and a yield stress of 10 GPa that no test reaches.
   */
  inline std::string
  elastic_rock()
  {
    return R"(
subsection Material
  subsection Elasticity
    set Young's modulus = 50 GPa
    set Poisson's ratio = 0.25
  end
  subsection Hardening
    set Table = 0 : 10000 MPa
  end
end
)";
  }

  /**
   * The shipped hardening table on a Drucker-Prager cone, without softening
   * and tensile damage: a smooth law without a bifurcation, which Newton
   * carries and on which two integrators or two partitions of one problem
   * must agree to their own accuracy. Append it after the material's
   * include.
   */
  inline std::string
  smooth_rock()
  {
    return R"(
subsection Material
  subsection Yield
    set Surface = drucker prager
  end
  subsection Softening
    set Enable softening = false
  end
  subsection Damage
    set Enable damage = false
    subsection Tension cut-off
      set Tensile strength = 0 MPa
    end
  end
end
)";
  }

  /** Damage and element erosion switched on (their default settings). */
  inline std::string
  damage_and_erosion()
  {
    return R"(
subsection Material
  subsection Damage
    set Enable damage = true
  end
end
subsection Erosion
  set Enable erosion = true
end
)";
  }
} // namespace rockcut_tests

#endif
