#include "imanav/fusion/filter_factory.hpp"

#include <stdexcept>
#include <string>

#include "imanav/filters/ckf.hpp"
#include "imanav/filters/ekf.hpp"
#include "imanav/filters/srukf.hpp"
#include "imanav/filters/ukf.hpp"

namespace imanav::fusion {

const char* toString(FilterKind kind) {
  switch (kind) {
    case FilterKind::kUkf: return "ukf";
    case FilterKind::kEkf: return "ekf";
    case FilterKind::kCkf: return "ckf";
    case FilterKind::kSrUkf: return "srukf";
  }
  return "?";
}

FilterKind filterKindFromString(std::string_view name) {
  for (FilterKind k : {FilterKind::kUkf, FilterKind::kEkf, FilterKind::kCkf, FilterKind::kSrUkf})
    if (name == toString(k)) return k;
  throw std::invalid_argument("unknown filter '" + std::string(name) + "' (ukf, ekf, ckf, srukf)");
}

std::unique_ptr<filters::Filter> makeFilter(FilterKind kind) {
  switch (kind) {
    case FilterKind::kUkf: return std::make_unique<filters::Ukf>();
    case FilterKind::kEkf: return std::make_unique<filters::Ekf>();
    case FilterKind::kCkf: return std::make_unique<filters::Ckf>();
    case FilterKind::kSrUkf: return std::make_unique<filters::SrUkf>();
  }
  throw std::invalid_argument("makeFilter: bad kind");
}

FilterFactory factoryFor(FilterKind kind) {
  return [kind] { return makeFilter(kind); };
}

}  // namespace imanav::fusion
