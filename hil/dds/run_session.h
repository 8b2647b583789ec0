#pragma once
// Everything DDS a run needs, in the order a runner calls it (moth run, tests):
//   DdsRunSession dds(options);            // before the run: config errors throw (exit code 2)
//   run_options.before_run = [&](rt::Executive& e) { dds.attach(e); };
//   run_options.after_run  = [&] { dds.detach(); };
//   outcome = run_scenario(...);  dds.finish(outcome.result);  dds.print_summary(stdout);
// attach() registers the publisher's row consumer and, when the scenario has the input slot
// "operator" (operator: {source: dds}), the operator subscriber, and starts both threads.
#include <cstdio>
#include <memory>
#include <string>

#include "hil/dds/domain.h"
#include "hil/dds/operator_input.h"
#include "hil/dds/publication_config.h"
#include "hil/dds/state_publisher.h"

namespace moth::hil::dds {

struct DdsRunOptions {
  std::string config;       // --dds-config (empty: MOTH_DDS_CONFIG, then the built-in file)
  long domain_id = -1;      // --dds-domain (< 0: ROS_DOMAIN_ID, then 0)
  std::string topics_file;  // --dds-topics (empty: the built-in config/dds/topics.yaml)
};

class DdsRunSession {
 public:
  // Throws DdsConfigError (DDS configuration, domain id) or config::ConfigError (the table).
  explicit DdsRunSession(const DdsRunOptions& options);
  ~DdsRunSession();
  DdsRunSession(const DdsRunSession&) = delete;
  DdsRunSession& operator=(const DdsRunSession&) = delete;

  void attach(rt::Executive& executive);
  void detach();
  void finish(const rt::RunResult& result);
  void print_summary(std::FILE* out) const;

  [[nodiscard]] const DdsDomain& domain() const noexcept { return *domain_; }
  [[nodiscard]] const PublicationConfig& publication() const noexcept { return publication_; }
  [[nodiscard]] const StatePublisher* publisher() const noexcept { return publisher_.get(); }
  [[nodiscard]] const OperatorInputSubscriber* operator_input() const noexcept {
    return operator_.get();
  }

 private:
  PublicationConfig publication_;
  std::unique_ptr<DdsDomain> domain_;
  std::unique_ptr<OperatorInputSubscriber> operator_;
  std::unique_ptr<StatePublisher> publisher_;
  OperatorInputCounts final_counts_{};
};

}  // namespace moth::hil::dds
