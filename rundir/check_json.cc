#include "rundir/check_json.h"

#include "rundir/errors.h"

#include <cmath>
#include <stdexcept>

namespace swellcheck::rundir
{
  namespace
  {
    nlohmann::json number_or_null(const double value)
    {
      return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
    }

    double number_or_nan(const nlohmann::json &value)
    {
      return value.is_number() ? value.get<double>() : NAN;
    }
  } // namespace

  nlohmann::json check_to_json(const compare::Check &check)
  {
    nlohmann::json json = {{"name", check.name},
                           {"value", number_or_null(check.value)},
                           {"reference", number_or_null(check.reference)},
                           {"tolerance", number_or_null(check.tolerance)},
                           {"kind", compare::to_string(check.kind)},
                           {"pass", check.pass},
                           {"advisory", check.advisory},
                           {"applicable", check.applicable},
                           {"note", check.note}};
    if (!check.reason.empty())
      json["reason"] = check.reason;
    return json;
  }

  std::vector<compare::Check> checks_from_json(const nlohmann::json &checks, const std::string &where)
  {
    std::vector<compare::Check> out;
    try
      {
        for (const auto &c : checks)
          {
            compare::Check check;
            check.name       = c.at("name").get<std::string>();
            check.value      = number_or_nan(c.at("value"));
            check.reference  = number_or_nan(c.at("reference"));
            check.tolerance  = number_or_nan(c.at("tolerance"));
            check.kind       = compare::tolerance_kind_from_string(c.at("kind").get<std::string>());
            check.pass       = c.at("pass").get<bool>();
            check.note       = c.value("note", "");
            check.advisory   = c.value("advisory", false);
            check.applicable = c.value("applicable", true);
            check.reason     = c.value("reason", "");
            out.push_back(check);
          }
      }
    catch (const nlohmann::json::exception &error)
      {
        throw InputError(where + ": expected checks [{name, value, reference, tolerance, kind, pass, "
                         "note}]: " + error.what());
      }
    catch (const std::invalid_argument &error)
      {
        throw InputError(where + ": " + error.what());
      }
    return out;
  }

  nlohmann::json claims_to_json(const std::vector<compare::Claim> &claims)
  {
    nlohmann::json out = nlohmann::json::array();
    for (const auto &c : claims)
      out.push_back({{"claim", c.claim},
                     {"paper", number_or_null(c.paper)},
                     {"value", number_or_null(c.value)},
                     {"interval", {number_or_null(c.low), number_or_null(c.high)}},
                     {"interval_from", c.interval_from},
                     {"status", c.reproduced ? "reproduced" : "not reproduced"},
                     {"reason", c.reason}});
    return out;
  }

  std::vector<compare::Claim> claims_from_json(const nlohmann::json &summary, const std::string &where)
  {
    std::vector<compare::Claim> out;
    if (!summary.contains("reproduction"))
      return out;
    try
      {
        for (const auto &c : summary.at("reproduction"))
          {
            compare::Claim claim;
            claim.claim         = c.at("claim").get<std::string>();
            claim.paper         = number_or_nan(c.at("paper"));
            claim.value         = number_or_nan(c.at("value"));
            claim.low           = number_or_nan(c.at("interval").at(0));
            claim.high          = number_or_nan(c.at("interval").at(1));
            claim.interval_from = c.value("interval_from", "");
            claim.reproduced    = c.at("status").get<std::string>() == "reproduced";
            claim.reason        = c.value("reason", "");
            out.push_back(claim);
          }
      }
    catch (const nlohmann::json::exception &error)
      {
        throw InputError(where + ": expected reproduction [{claim, paper, value, interval [lo, hi], "
                         "status, reason}]: " + error.what());
      }
    return out;
  }
} // namespace swellcheck::rundir
