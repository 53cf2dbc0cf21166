#include "usv/planning/route_costs.hpp"

#include <stdexcept>
#include <string>

namespace usv::planning {

void RouteCosts::check() const {
  if (!unseen_land_range().contains(unseen_land)) {
    throw std::invalid_argument("the cost of unseen land must be " +
                                unseen_land_range().text(false) + ", not " +
                                std::to_string(unseen_land));
  }
  if (!prior_cells_range().contains(unseen_land_prior_cells)) {
    throw std::invalid_argument("unseen_land_prior_cells must be " +
                                prior_cells_range().text(false) + ", not " +
                                std::to_string(unseen_land_prior_cells));
  }
  if (!landmass_prior_cells_range().contains(landmass_prior_cells)) {
    throw std::invalid_argument("unseen_land_landmass_prior_cells must be " +
                                landmass_prior_cells_range().text(false) + ", not " +
                                std::to_string(landmass_prior_cells));
  }
  if (landmass_prior_cells != 0.0 && !learns_unseen_land()) {
    throw std::invalid_argument(
        "unseen_land_landmass_prior_cells learns unseen_land_cost per landmass, which is not "
        "learned here: set unseen_land_cost and unseen_land_prior_cells too, or leave "
        "unseen_land_landmass_prior_cells out");
  }
  if (!unknown_range().contains(unknown)) {
    throw std::invalid_argument("the cost of unknown cells must be " + unknown_range().text(false) +
                                ", not " + std::to_string(unknown));
  }
  if (defer_repricing && !learns_unseen_land()) {
    throw std::invalid_argument(
        "defer_repricing defers the repricing of a learned unseen_land_cost, which is not "
        "learned here: set unseen_land_cost and unseen_land_prior_cells too, or leave "
        "defer_repricing out");
  }
  if (unseen_land_prior_cells != 0.0 && trusts_chart()) {
    throw std::invalid_argument(
        "unseen_land_prior_cells learns unseen_land_cost, which is 0 (the chart trusted): set "
        "unseen_land_cost too, or leave unseen_land_prior_cells out");
  }
}

}  // namespace usv::planning
