#include "hil/dds/run_session.h"

namespace moth::hil::dds {

DdsRunSession::DdsRunSession(const DdsRunOptions& options) {
  publication_ = options.topics_file.empty() ? default_publication_config()
                                             : read_publication_config(options.topics_file);
  const DdsConfigChoice config = choose_dds_config(options.config);
  domain_ = std::make_unique<DdsDomain>(config, choose_domain_id(options.domain_id));
}

DdsRunSession::~DdsRunSession() { detach(); }

void DdsRunSession::attach(rt::Executive& executive) {
  if (executive.inputs().contains(kOperatorInput)) {
    operator_ = std::make_unique<OperatorInputSubscriber>(domain_->participant(),
                                                          publication_.operator_input, executive);
  }
  publisher_ = std::make_unique<StatePublisher>(domain_->participant(), publication_, executive,
                                                operator_.get());
  publisher_->start();
  if (operator_) operator_->start();
}

void DdsRunSession::detach() {
  if (publisher_) publisher_->join();
  if (operator_) {
    operator_->stop();
    final_counts_ = operator_->counts();
  }
}

void DdsRunSession::finish(const rt::RunResult& result) {
  if (publisher_) publisher_->publish_final(result);
}

void DdsRunSession::print_summary(std::FILE* out) const {
  if (!publisher_) return;
  const auto topics = publisher_->topics();
  std::fprintf(out, "dds        domain %d (%s): %zu topics, %llu rows read, %llu snapshots lost\n",
               static_cast<int>(domain_->domain_id()), domain_->config().origin.c_str(),
               topics.size() + 3, static_cast<unsigned long long>(publisher_->rows_read()),
               static_cast<unsigned long long>(publisher_->rows_lost()));
  for (const auto& t : topics) {
    std::fprintf(out, "  %-30s %-28s %7.1f Hz  %llu written%s\n", t.ros_name.c_str(),
                 t.type.c_str(), t.rate_hz, static_cast<unsigned long long>(t.written),
                 t.write_errors > 0
                     ? (", " + std::to_string(t.write_errors) + " write errors").c_str()
                     : "");
  }
  for (const auto& s : publisher_->skipped()) {
    std::fprintf(out, "  %-30s not published: the run has no signal %s\n", s.ros_name.c_str(),
                 s.missing_signal.c_str());
  }
  if (operator_) {
    const OperatorInputCounts& c = final_counts_;
    std::fprintf(out,
                 "operator   %s: %llu received, %llu accepted, rejected %llu not finite, %llu out "
                 "of bounds, %llu not armed; %llu stale timeouts\n",
                 publication_.operator_input.ros_name.c_str(),
                 static_cast<unsigned long long>(c.received),
                 static_cast<unsigned long long>(c.accepted),
                 static_cast<unsigned long long>(c.rejected_not_finite),
                 static_cast<unsigned long long>(c.rejected_out_of_bounds),
                 static_cast<unsigned long long>(c.rejected_not_armed),
                 static_cast<unsigned long long>(c.stale_timeouts));
  }
}

}  // namespace moth::hil::dds
