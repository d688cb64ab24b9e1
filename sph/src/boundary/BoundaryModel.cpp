#include "sph/boundary/BoundaryModel.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace sph {

AnyBoundaryModel makeBoundaryModel(StaticBoundary walls, DynamicBoundary bodies, const FluidParameters& parameters,
                                   const AnyKernelSet& kernels) {
  const std::string& name = parameters.boundary.model;
  if (name == "akinci2012")
    return AnyBoundaryModel(std::in_place_type<BoundaryAkinci2012>, std::move(walls), std::move(bodies), parameters,
                            kernels);
  if (name == "adami2012")
    return AnyBoundaryModel(std::in_place_type<BoundaryAdami2012>, std::move(walls), std::move(bodies), parameters,
                            kernels);
  std::string known;
  for (const std::string_view model : kBoundaryModelNames) known += (known.empty() ? "" : ", ") + std::string(model);
  throw std::invalid_argument("unknown boundary model '" + name + "'; known: " + known);
}

}  // namespace sph
