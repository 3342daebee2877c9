// SPDX-License-Identifier: MIT
// Run under mpiexec by the ctest campaign.mpi_failure: a campaign whose recorder throws for the state "bad" (as a
// user's code may) must stop the whole MPI run with that error, naming the rank and the task, and exit non-zero;
// what was stored stays usable. Argument: the store folder.
#include <mpi.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "polygrain/campaign/campaign.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/mpi/run_campaign_mpi.hpp"
#include "polygrain/protocol/lab_simulation.hpp"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  namespace pc = polygrain::campaign;
  namespace protocol = polygrain::protocol;
  using lab = protocol::lab_simulation<double>;
  protocol::protocol_parameters<double> prm;
  prm.alpha4 = 20;
  prm.stage_fraction = 0.25;
  prm.relaxation.window = 10;
  prm.relaxation.max_time = 200;
  auto const sample = std::make_shared<polygrain::geometry::sample<double> const>(polygrain::geometry::build_sample(
      polygrain::geometry::voronoi_tessellation<double>(4, 4, prm.material.ell, 1)));
  std::vector<pc::campaign_state<double>> states{pc::state_at<double>("bad", 160e3, 0.0)};
  pc::campaign<lab> c("mpi_failure", states, prm, [sample, prm] { return protocol::make_lab_simulation(*sample, prm); },
                      [](pc::campaign_state<double> const& s, lab const&, protocol::preparation_report<double> const&,
                         std::filesystem::path const&) {
                        if (s.label == "bad") throw std::runtime_error("the recorder of this test refuses 'bad'");
                      });
  pc::campaign_options o;
  o.progress = nullptr;
  polygrain::mpi::run_campaign_mpi(c, argc > 1 ? argv[1] : "mpi-failure-store", MPI_COMM_WORLD, o);
  MPI_Finalize();
  std::puts("mpi_failure: the run did not stop");
  return 0;  // the test expects a failure: reaching here fails it (see tests/CMakeLists.txt)
}
