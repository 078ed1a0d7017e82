#include "rundir/sample_files.h"

#include "rundir/csv_reader.h"
#include "rundir/csv_writer.h"
#include "rundir/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <unordered_map>

namespace swellcheck::rundir
{
  namespace
  {
    const std::vector<std::string> particle_columns = {"id", "x", "y", "D"};
    const std::vector<std::string> bond_columns     = {"i",       "j",       "arm_i_x",
                                                   "arm_i_y", "arm_j_x", "arm_j_y",
                                                   "rotation_reference"};

    std::string particles_text(const dem::Sample &sample)
    {
      std::ostringstream out;
      CsvWriter          csv(out, particle_columns);
      const auto        &p = sample.particles;
      for (std::size_t k = 0; k < p.size(); ++k)
        csv.row({p.id[k], p.x[k], p.y[k], p.diameter[k]});
      return out.str();
    }

    std::string bonds_text(const dem::Sample &sample)
    {
      std::ostringstream out;
      CsvWriter          csv(out, bond_columns);
      const auto        &b = sample.bonds;
      const auto        &p = sample.particles;
      for (std::size_t k = 0; k < b.size(); ++k)
        csv.row({p.id[b.i[k]], p.id[b.j[k]], b.arm_i_x[k], b.arm_i_y[k], b.arm_j_x[k],
                 b.arm_j_y[k], b.rotation_reference[k]});
      return out.str();
    }

    /// A prepared sample's geometry and topology; InputError naming the
    /// file and line of the first disk or bond that breaks a rule.
    void check_sample_geometry(const dem::Sample &sample, const CsvTable &particles, const CsvTable &bonds,
                               const dem::SampleParameters &expected)
    {
      const auto  &p     = sample.particles;
      const double d_min = expected.minimum_diameter, d_max = expected.minimum_diameter * expected.diameter_ratio;
      const auto   at    = [&](const CsvTable &table, const std::size_t row) {
        return table.file() + ": line " + std::to_string(table.line(row)) + ": ";
      };
      for (std::size_t k = 0; k < p.size(); ++k)
        {
          if (!(p.diameter[k] >= d_min * (1.0 - 1e-9) && p.diameter[k] <= d_max * (1.0 + 1e-9)))
            throw InputError(at(particles, k) + "D = " + std::to_string(p.diameter[k]) +
                             ": expected a diameter in [D_min, D_max] = [" + std::to_string(d_min) + ", " +
                             std::to_string(d_max) + "] (Sample/minimum diameter and diameter ratio)");
          const double r = std::hypot(p.x[k] - sample.centre_x, p.y[k] - sample.centre_y);
          if (!(r <= sample.initial_radius + d_max))
            throw InputError(at(particles, k) + "the disk lies " + std::to_string(r) +
                             " from the centre, outside the sample (R0 = " + std::to_string(sample.initial_radius) +
                             " in sample.json)");
        }
      // Coinciding disks: centres nearer than half the sum of the radii
      // (a prepared sample overlaps by about 1e-3 D). A grid of D_max cells.
      std::unordered_map<long long, std::vector<std::uint32_t>> cells;
      const auto cell_of = [&](const double x, const double y) {
        return std::pair<long long, long long>{static_cast<long long>(std::floor(x / d_max)),
                                               static_cast<long long>(std::floor(y / d_max))};
      };
      const auto key_of = [](const long long cx, const long long cy) { return cx * 2000003LL + cy; };
      for (std::uint32_t k = 0; k < p.size(); ++k)
        {
          const auto [cx, cy] = cell_of(p.x[k], p.y[k]);
          for (long long dx = -1; dx <= 1; ++dx)
            for (long long dy = -1; dy <= 1; ++dy)
              if (const auto found = cells.find(key_of(cx + dx, cy + dy)); found != cells.end())
                for (const std::uint32_t other : found->second)
                  if (std::hypot(p.x[k] - p.x[other], p.y[k] - p.y[other]) <
                      0.25 * (p.diameter[k] + p.diameter[other]))
                    throw InputError(at(particles, k) + "particle " + std::to_string(p.id[k]) +
                                     " coincides with particle " + std::to_string(p.id[other]) +
                                     " (line " + std::to_string(particles.line(other)) +
                                     "): their centres are nearer than half the sum of their radii");
          cells[key_of(cx, cy)].push_back(k);
        }
      if (sample.bonds.size() == 0)
        throw InputError(bonds.file() + ": no bonds: a cohesive sample has bonds between touching disks");
      std::unordered_map<std::uint64_t, std::size_t> seen; // (min, max) local pair -> row
      const auto &b = sample.bonds;
      for (std::size_t k = 0; k < b.size(); ++k)
        {
          const std::uint32_t i = b.i[k], j = b.j[k];
          if (i == j)
            throw InputError(at(bonds, k) + "a bond of particle " + std::to_string(p.id[i]) + " to itself");
          const std::uint64_t pair = (std::uint64_t(std::min(i, j)) << 32) | std::max(i, j);
          if (const auto [it, added] = seen.emplace(pair, k); !added)
            throw InputError(at(bonds, k) + "the bond " + std::to_string(p.id[i]) + "-" + std::to_string(p.id[j]) +
                             " is given twice (first at line " + std::to_string(bonds.line(it->second)) + ")");
          const double distance = std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]);
          const double contact  = 0.5 * (p.diameter[i] + p.diameter[j]);
          if (std::abs(distance - contact) > 0.1 * d_min)
            throw InputError(at(bonds, k) + "particles " + std::to_string(p.id[i]) + " and " +
                             std::to_string(p.id[j]) + " are bonded but do not touch (centre distance " +
                             std::to_string(distance) + ", sum of radii " + std::to_string(contact) + ")");
        }
    }
  } // namespace

  std::string sample_content_hash(const SampleTexts &texts, const std::string &where)
  {
    nlohmann::json info = read_sample_information(texts.sample_json, where);
    if (!info.is_object())
      throw InputError(where + "/sample.json: expected a JSON object");
    info.erase("hash");
    std::uint64_t hash = 14695981039346656037ull;
    const auto    mix  = [&hash](const std::string &text) {
      for (const unsigned char c : text)
        {
          hash ^= c;
          hash *= 1099511628211ull;
        }
    };
    mix(texts.particles_csv);
    mix("\n--bonds--\n");
    mix(texts.bonds_csv);
    mix("\n--sample.json--\n");
    mix(info.dump());
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
    return std::string("fnv1a64:") + buffer;
  }

  nlohmann::json sample_parameters_json(const dem::SampleParameters &p)
  {
    nlohmann::json json = {{"particles", p.particles},
            {"minimum diameter", p.minimum_diameter},
            {"diameter ratio", p.diameter_ratio},
            {"compaction friction", p.compaction_friction},
            {"density", p.density},
            {"seed", p.seed},
            {"equilibrium tolerance", p.equilibrium_tolerance}};
    // Only when not the first procedure's: samples written before the key
    // existed (the embedded one among them) still match their parameters.
    if (p.placement != dem::Placement::random)
      json["placement"] = dem::to_string(p.placement);
    return json;
  }

  void write_sample_directory(const RunDirectory &directory, const dem::Sample &sample,
                              const dem::SampleParameters &parameters,
                              const nlohmann::json        &information)
  {
    const std::string particles = particles_text(sample);
    const std::string bonds     = bonds_text(sample);
    nlohmann::json    json      = information;
    json["n_particles"]         = sample.particles.size();
    json["n_bonds"]             = sample.bonds.size();
    json["R0"]                  = sample.initial_radius;
    json["centre"]              = {sample.centre_x, sample.centre_y};
    json["seed"]                = parameters.seed;
    json["parameters"]          = sample_parameters_json(parameters);
    json.erase("hash");
    json["hash"] = sample_content_hash({particles, bonds, json.dump()});
    // sample.json last: a directory without it is not a sample.
    directory.write_text("sample/particles.csv", particles);
    directory.write_text("sample/bonds.csv", bonds);
    directory.write_text("sample/sample.json", json.dump(2) + "\n");
  }

  nlohmann::json read_sample_information(const std::string &sample_json, const std::string &where)
  {
    try
      {
        return nlohmann::json::parse(sample_json);
      }
    catch (const nlohmann::json::exception &error)
      {
        throw InputError(where + "/sample.json: not valid JSON (" + printable(error.what(), 200) + ")");
      }
  }

  dem::Sample read_sample(const SampleTexts &texts, const std::string &where,
                          const dem::SampleParameters &expected)
  {
    return read_sample(SampleTexts(texts), where, expected);
  }

  dem::Sample read_sample(SampleTexts &&texts, const std::string &where, const dem::SampleParameters &expected)
  {
    const nlohmann::json info = read_sample_information(texts.sample_json, where);
    const auto           key  = [&](const char *name) -> const nlohmann::json & {
      if (!info.contains(name))
        throw InputError(where + "/sample.json: key '" + name + "' is missing");
      return info.at(name);
    };
    if (!info.is_object())
      throw InputError(where + "/sample.json: expected a JSON object");
    const std::string hash = sample_content_hash(texts, where);
    if (!key("hash").is_string() || key("hash").get<std::string>() != hash)
      throw InputError(where + ": the files do not match the hash in sample.json (expected " +
                       (key("hash").is_string() ? key("hash").get<std::string>() : "a string") +
                       ", the files give " + hash +
                       "): particles.csv, bonds.csv or sample.json was altered; prepare the sample again");
    const nlohmann::json wanted = sample_parameters_json(expected);
    for (const auto &[name, value] : wanted.items())
      if (!key("parameters").contains(name) || key("parameters").at(name) != value)
        throw InputError(where + "/sample.json: parameters/" + name + " = " +
                         (key("parameters").contains(name) ? key("parameters").at(name).dump()
                                                           : std::string("(missing)")) +
                         ", but the scene's Sample/" + name + " = " + value.dump() +
                         ": the sample was made for other parameters");

    dem::Sample sample;
    const CsvTable particles(std::move(texts.particles_csv), where + "/particles.csv");
    particles.require_columns(particle_columns);
    std::unordered_map<std::uint64_t, std::uint32_t> local;
    sample.particles.reserve(particles.rows());
    for (std::size_t row = 0; row < particles.rows(); ++row)
      {
        const std::uint64_t id = particles.unsigned_integer(row, "id");
        const double        D  = particles.number(row, "D");
        if (!(D > 0.0))
          throw InputError(particles.file() + ": line " + std::to_string(particles.line(row)) +
                           ", column D: expected a positive diameter");
        if (!local.emplace(id, static_cast<std::uint32_t>(row)).second)
          throw InputError(particles.file() + ": line " + std::to_string(particles.line(row)) +
                           ": particle id " + std::to_string(id) + " appears twice");
        sample.particles.add(id, particles.number(row, "x"), particles.number(row, "y"), D,
                             expected.density);
      }

    const CsvTable bonds(std::move(texts.bonds_csv), where + "/bonds.csv");
    bonds.require_columns(bond_columns);
    auto &b = sample.bonds;
    b.reserve(bonds.rows());
    for (std::size_t row = 0; row < bonds.rows(); ++row)
      {
        std::uint32_t ends[2];
        for (int e = 0; e < 2; ++e)
          {
            const char         *column = e == 0 ? "i" : "j";
            const std::uint64_t id     = bonds.unsigned_integer(row, column);
            const auto          found  = local.find(id);
            if (found == local.end())
              throw InputError(bonds.file() + ": line " + std::to_string(bonds.line(row)) +
                               ", column " + column + ": particle id " + std::to_string(id) +
                               " is not in particles.csv");
            ends[e] = found->second;
          }
        b.add(ends[0], ends[1], bonds.number(row, "arm_i_x"), bonds.number(row, "arm_i_y"),
              bonds.number(row, "arm_j_x"), bonds.number(row, "arm_j_y"),
              bonds.number(row, "rotation_reference"));
      }
    if (!key("R0").is_number() || !std::isfinite(key("R0").get<double>()) || !(key("R0").get<double>() > 0.0))
      throw InputError(where + "/sample.json: R0: expected a positive number");
    sample.initial_radius = key("R0").get<double>();
    if (!key("centre").is_array() || key("centre").size() != 2 || !key("centre")[0].is_number() ||
        !key("centre")[1].is_number())
      throw InputError(where + "/sample.json: centre: expected [x, y], two numbers");
    sample.centre_x = key("centre")[0].get<double>();
    sample.centre_y = key("centre")[1].get<double>();
    if (sample.particles.size() != expected.particles)
      throw InputError(where + "/particles.csv: " + std::to_string(sample.particles.size()) +
                       " particles, but the scene's Sample/particles = " +
                       std::to_string(expected.particles));
    for (const auto &[name, count] : {std::pair<const char *, std::size_t>{"n_particles", sample.particles.size()},
                                      {"n_bonds", sample.bonds.size()}})
      if (!key(name).is_number_unsigned() || key(name).get<std::size_t>() != count)
        throw InputError(where + "/sample.json: " + name + " = " + printable(key(name).dump()) + ", but the files hold " +
                         std::to_string(count));
    check_sample_geometry(sample, particles, bonds, expected);
    return sample;
  }

  dem::Sample read_sample_directory(const std::filesystem::path &directory,
                                    const dem::SampleParameters &expected)
  {
    SampleTexts texts;
    texts.particles_csv = read_text_file(directory / "particles.csv");
    texts.bonds_csv     = read_text_file(directory / "bonds.csv");
    texts.sample_json   = read_text_file(directory / "sample.json");
    return read_sample(std::move(texts), directory.string(), expected);
  }
} // namespace swellcheck::rundir
