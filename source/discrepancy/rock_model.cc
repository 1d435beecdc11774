#include <rockcut/discrepancy/rock_model.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/triaxial/triaxial_test.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace rockcut
{
  namespace discrepancy
  {
    namespace
    {
      /** 64-bit FNV-1a: a hash that is the same on every machine. */
      std::string
      stable_hash(const std::string &text)
      {
        std::uint64_t h = 1469598103934665603ull;
        for (const unsigned char c : text)
          {
            h ^= c;
            h *= 1099511628211ull;
          }
        std::ostringstream s;
        s << std::hex << std::setw(16) << std::setfill('0') << h;
        return s.str();
      }

      /**
       * Every value of the rock law that a run depends on, for the cache
       * key (the expanded prm is in the key too, but a prm given as a
       * string has none).
       */
      std::string
      material_fingerprint(const material::MaterialParameters &m)
      {
        std::ostringstream s;
        s << std::setprecision(17) << m.elasticity.youngs_modulus << ','
          << m.elasticity.poisson_ratio << ','
          << static_cast<int>(m.yield.surface) << ',' << m.yield.friction_angle
          << ',' << m.yield.dilation_angle << ','
          << static_cast<int>(m.yield.match) << ','
          << static_cast<int>(m.yield.strength_input) << ','
          << m.relaxation_time << ",table";
        for (const auto &p : m.hardening.table)
          s << ',' << p.first << ':' << p.second;
        const auto &f = m.softening;
        s << ",softening," << f.enabled << ',' << f.residual_strength << ','
          << f.residual_friction_angle << ',' << f.softening_strain << ','
          << f.ductility_pressure << ',' << f.dilatancy_decay_strain;
        const auto &d = m.damage;
        s << ",damage," << d.enabled << ',' << d.max_damage << ','
          << d.viscosity << ',' << d.tensile_strength << ','
          << d.tensile_fracture_energy << ','
          << d.tensile_regularisation_length;
        return s.str();
      }
    } // namespace

    RockModel::RockModel(const material::MaterialParameters   &base_material,
                         const std::vector<std::string>       &base_parameters,
                         const std::vector<std::string>       &effects,
                         const std::vector<TestSpecification> &tests,
                         const std::vector<ObservationInfo>   &observations,
                         const RockModelOptions               &options,
                         const MPI_Comm                        comm)
      : fit(base_material, base_parameters)
      , tests(tests)
      , observed(observations)
      , by_test(tests.size())
      , options(options)
      , comm(comm)
    {
      for (unsigned int i = 0; i < observed.size(); ++i)
        for (unsigned int t = 0; t < tests.size(); ++t)
          if (tests[t].id == observed[i].test_id)
            by_test[t].push_back(i);
      for (const auto &p : fit.parameters())
        {
          ModelParameter m;
          m.name  = p.name;
          m.start = p.start;
          m.lower = p.lower;
          m.upper = p.upper;
          m.step  = std::max(options.base_step_fraction * std::abs(p.start),
                            1e-6 * (p.upper - p.lower));
          m.unit  = p.unit;
          m.unit_factor = p.unit_factor;
          model_parameters.push_back(m);
        }
      for (const std::string &name : effects)
        {
          std::unique_ptr<Effect> effect;
          try
            {
              effect = EffectRegistry::create(name);
            }
          catch (const std::invalid_argument &)
            {
              std::string allowed;
              for (const auto &n : EffectRegistry::names())
                allowed += (allowed.empty() ? "" : ", ") + n;
              throw InputError(
                "Discrepancy/Candidate effects: unknown effect '" + name +
                "'; allowed: " + allowed);
            }
          for (ModelParameter p : effect->parameters())
            {
              p.effect        = effect->name();
              p.prerequisites = effect->prerequisites();
              model_parameters.push_back(p);
            }
          effect_list.push_back(std::move(effect));
        }
      for (const auto &test : tests)
        if (test.kind == TestKind::cutting && !options.cutting_setup)
          throw InputError("Discrepancy/Tests file: test '" + test.id +
                           "' is a cutting test, but no cut is set up");
    }

    ModelConfiguration
    RockModel::configuration(const std::vector<double> &values) const
    {
      const unsigned int n_base = fit.parameters().size();
      ModelConfiguration c;
      c.material =
        fit.apply(std::vector<double>(values.begin(), values.begin() + n_base));
      c.reference_rate = options.reference_rate;
      unsigned int k   = n_base;
      for (const auto &effect : effect_list)
        {
          const unsigned int  n = effect->parameters().size();
          std::vector<double> v(values.begin() + k, values.begin() + k + n);
          effect->apply(v, c);
          k += n;
        }
      return c;
    }

    std::vector<double>
    RockModel::run_triaxial(const ModelConfiguration &configuration,
                            const unsigned int        t) const
    {
      const material::MaterialParameters &material   = configuration.material;
      double                              max_strain = 0;
      for (const unsigned int i : by_test[t])
        max_strain = std::max(max_strain, observed[i].x);
      const auto curve =
        triaxial::run_triaxial_test(material::make_rock_law(material),
                                    tests[t].confinement,
                                    max_strain,
                                    options.strain_steps,
                                    options.characteristic_length);
      std::vector<double> prediction;
      for (const unsigned int i : by_test[t])
        {
          const auto at = triaxial::interpolate(curve, observed[i].x);
          prediction.push_back(
            observed[i].channel == "deviatoric_stress" ? at.first : at.second);
        }
      return prediction;
    }

    std::vector<double>
    RockModel::run_cutting(const ModelConfiguration &configuration,
                           const unsigned int        t) const
    {
      const CuttingPrediction cut = run_cutting_test(*options.cutting_setup,
                                                     tests[t],
                                                     configuration,
                                                     options.cutting);
      std::vector<double>     prediction;
      for (const unsigned int i : by_test[t])
        prediction.push_back(observed[i].channel == "cutting_force" ?
                               cut.cutting_force :
                               cut.normal_force);
      return prediction;
    }

    std::vector<double>
    RockModel::run_test(const std::vector<double> &all_values,
                        const unsigned int         t) const
    {
      const TestSpecification &test = tests[t];
      // The parameters of effects that cannot change this kind of test are
      // set to 0, so that their sensitivity runs are served by the cache.
      std::vector<double> values = all_values;
      unsigned int        k      = fit.parameters().size();
      for (const auto &effect : effect_list)
        {
          const auto         kinds = effect->affected_kinds();
          const unsigned int n     = effect->parameters().size();
          if (std::find(kinds.begin(), kinds.end(), test.kind) == kinds.end())
            std::fill(values.begin() + k, values.begin() + k + n, 0.0);
          k += n;
        }
      std::ostringstream key;
      // One line: the prm text enters through its hash.
      key << std::setprecision(17) << stable_hash(options.base_key) << '|'
          << material_fingerprint(fit.apply(fit.start_values())) << '|'
          << options.strain_steps << '|' << options.characteristic_length << '|'
          << options.reference_rate << '|' << test.id << '|' << test.confinement
          << '|' << test.strain_rate << '|' << test.back_rake << '|'
          << test.chamfer << '|' << test.depth_of_cut << '|'
          << options.cutting.realisations << '|' << options.cutting.window_start
          << '|' << options.cutting.steps_factor;
      for (const double v : values)
        key << '|' << v;
      for (const unsigned int i : by_test[t])
        key << '|' << observed[i].channel << ':' << observed[i].x;
      const std::string file =
        options.cache_directory.empty() ?
          "" :
          options.cache_directory + "/" + stable_hash(key.str()) + ".run";
      std::vector<double> prediction;
      if (!file.empty())
        {
          std::ifstream in(file);
          std::string   stored_key;
          if (in && std::getline(in, stored_key) && stored_key == key.str())
            {
              double v;
              while (in >> v)
                prediction.push_back(v);
              if (prediction.size() == by_test[t].size())
                {
                  ++local_hits;
                  return prediction;
                }
              prediction.clear();
            }
        }

      // The rate effect scales the strength at the test's rate.
      ModelConfiguration c = configuration(values);
      const double       factor =
        1 + c.rate_sensitivity * std::log(test.strain_rate / c.reference_rate);
      if (!(factor > 0))
        throw std::runtime_error("the rate factor is not positive");
      for (auto &point : c.material.hardening.table)
        point.second *= factor;
      prediction =
        test.kind == TestKind::cutting ? run_cutting(c, t) : run_triaxial(c, t);
      ++local_runs;
      if (!file.empty())
        {
          std::ofstream out(file);
          out << key.str() << '\n' << std::setprecision(17);
          for (const double v : prediction)
            out << v << '\n';
        }
      return prediction;
    }

    std::vector<std::vector<double>>
    RockModel::predict(
      const std::vector<std::vector<double>> &parameter_sets) const
    {
      const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(comm);
      const unsigned int n_ranks =
        dealii::Utilities::MPI::n_mpi_processes(comm);
      const unsigned int n_obs = observed.size();
      // One job per (parameter set, test), dealt to the ranks back and
      // forth (0, 1, ..., n-1, n-1, ..., 0, ...) so that tests whose cost
      // grows with their index spread evenly; a failed run (no
      // convergence) gives NaN predictions.
      const auto owner = [](const unsigned int job, const unsigned int n) {
        const unsigned int lap = job / n, place = job % n;
        return lap % 2 == 0 ? place : n - 1 - place;
      };
      std::vector<double> flat(parameter_sets.size() * n_obs, 0.0);
      unsigned int        job         = 0;
      const unsigned int  runs_before = local_runs, hits_before = local_hits;
      for (unsigned int s = 0; s < parameter_sets.size(); ++s)
        for (unsigned int t = 0; t < tests.size(); ++t, ++job)
          if (owner(job, n_ranks) == rank)
            {
              std::vector<double> p;
              try
                {
                  p = run_test(parameter_sets[s], t);
                }
              catch (const std::exception &)
                {
                  p.assign(by_test[t].size(), std::nan(""));
                }
              for (unsigned int k = 0; k < by_test[t].size(); ++k)
                flat[s * n_obs + by_test[t][k]] = p[k];
            }
      const int ierr = MPI_Allreduce(MPI_IN_PLACE,
                                     flat.data(),
                                     static_cast<int>(flat.size()),
                                     MPI_DOUBLE,
                                     MPI_SUM,
                                     comm);
      AssertThrowMPI(ierr);
      runs += dealii::Utilities::MPI::sum(local_runs - runs_before, comm);
      cache_hits += dealii::Utilities::MPI::sum(local_hits - hits_before, comm);
      std::vector<std::vector<double>> result(parameter_sets.size());
      for (unsigned int s = 0; s < parameter_sets.size(); ++s)
        result[s].assign(flat.begin() + s * n_obs,
                         flat.begin() + (s + 1) * n_obs);
      return result;
    }
  } // namespace discrepancy
} // namespace rockcut
