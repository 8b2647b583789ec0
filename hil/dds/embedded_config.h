#pragma once
// config/dds/loopback.xml and config/dds/topics.yaml as they were at build time, compiled into
// the program (embedded_config.cc.in), so the defaults work from any working directory.
namespace moth::hil::dds {
extern const char* const kEmbeddedLoopbackXml;
extern const char* const kEmbeddedTopicsYaml;
}  // namespace moth::hil::dds
