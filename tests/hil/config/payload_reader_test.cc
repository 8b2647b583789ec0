// The payload reader: one mistake gives one error, at the key that holds it (file:line:col).
#include "hil/config/payload_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "model_test_util.h"

namespace moth::hil::config {
namespace {

using test::errors_of;
using ::testing::ElementsAre;
using ::testing::EndsWith;
using ::testing::HasSubstr;

std::vector<std::string> payload_errors(const std::string& name, const std::string& text) {
  return errors_of(name, text, [](Map& root, Document& doc) { (void)read_payload(root, doc); });
}

TEST(PayloadReader, ReadsMassAndDiagonalOrFullInertia) {
  Document doc =
      Document::parse("mass_kg: 300\ninertia_kgm2: [1, 0.1, 0, 0.1, 2, 0, 0, 0, 3]\n", "p.yaml");
  Map root = doc.root();
  const control::PayloadModel m = read_payload(root, doc);
  root.done();
  EXPECT_FALSE(doc.has_errors());
  EXPECT_EQ(m.mass_kg, 300.0);
  EXPECT_EQ(m.inertia_B_kgm2(0, 1), 0.1);
  EXPECT_EQ(m.inertia_B_kgm2(2, 2), 3.0);
}

// An invalid mass is one error: not also "missing required key 'mass_kg'".
TEST(PayloadReader, AnInvalidMassIsOneErrorAtTheMass) {
  const char* inertia = "inertia_kgm2: [1, 1, 1]\n";
  EXPECT_THAT(
      payload_errors("neg.yaml", std::string("mass_kg: -4500\n") + inertia),
      ElementsAre(EndsWith("/neg.yaml:1:10: mass_kg: expected a positive number, got -4500")));
  EXPECT_THAT(payload_errors("zero.yaml", std::string("mass_kg: 0\n") + inertia),
              ElementsAre(EndsWith("/zero.yaml:1:10: mass_kg: expected a positive number, got 0")));
  EXPECT_THAT(
      payload_errors("nan.yaml", std::string("mass_kg: .nan\n") + inertia),
      ElementsAre(EndsWith("/nan.yaml:1:10: mass_kg: expected a positive number, got '.nan'")));
  EXPECT_THAT(
      payload_errors("str.yaml", std::string("mass_kg: heavy\n") + inertia),
      ElementsAre(EndsWith("/str.yaml:1:10: mass_kg: expected a positive number, got 'heavy'")));
}

TEST(PayloadReader, AWrongNumberOfInertiaValuesIsOneError) {
  EXPECT_THAT(
      payload_errors("i2.yaml", "mass_kg: 500\ninertia_kgm2: [1, 2]\n"),
      ElementsAre(EndsWith("/i2.yaml:2:15: inertia_kgm2: expected 3 numbers (the diagonal) or 9 "
                           "(the tensor, row-major), got 2")));
}

TEST(PayloadReader, ANonPhysicalInertiaIsOneErrorAtTheInertia) {
  const auto indefinite = payload_errors("indef.yaml", "mass_kg: 500\ninertia_kgm2: [1, -2, 1]\n");
  ASSERT_EQ(indefinite.size(), 1u);
  EXPECT_THAT(indefinite[0],
              HasSubstr("/indef.yaml:2:15: inertia_kgm2: expected a positive definite matrix"));
  const auto skew =
      payload_errors("skew.yaml", "mass_kg: 500\ninertia_kgm2: [1, 0.5, 0, 0, 1, 0, 0, 0, 1]\n");
  ASSERT_EQ(skew.size(), 1u);
  EXPECT_THAT(skew[0], HasSubstr("/skew.yaml:2:15: inertia_kgm2: expected a symmetric matrix"));
  // The reader applies the model's own check (control::inertia_problem), so a tensor that
  // validate() refuses (here 1 + 1 < 3: no real body) is refused here too, at the key.
  const auto triangle = payload_errors("tri.yaml", "mass_kg: 500\ninertia_kgm2: [1, 1, 3]\n");
  ASSERT_EQ(triangle.size(), 1u);
  EXPECT_THAT(triangle[0], HasSubstr("/tri.yaml:2:15: inertia_kgm2: principal moments 1, 1, 3 "
                                     "kg*m^2 violate the triangle inequality"));
}

TEST(PayloadReader, MissingKeysAreReportedOnceEach) {
  EXPECT_THAT(payload_errors("nomass.yaml", "name: x\ninertia_kgm2: [1, 1, 1]\n"),
              ElementsAre(EndsWith(
                  "/nomass.yaml:1:1: (top level): missing required key 'mass_kg' (a positive "
                  "number)")));
}

TEST(PayloadReader, AnErrorInTheReferencedFileIsCollectedAtItsOwnPosition) {
  test::write_file("bad-payload-file.yaml", "name: p\nmass_kg: -3\ninertia_kgm2: [1, 1, 1]\n");
  // The inline inertia is fine; the file's mass is wrong and reported there, once, with no
  // "missing mass_kg" for the holder and no exception that would hide the holder's own errors.
  const auto errors = errors_of(
      "holder.yaml", "payload: {file: bad-payload-file.yaml, inertia_kgm2: [2, 2, 2]}\nx: 1\n",
      [](Map& root, Document& doc) {
        Map p = root.map("payload");
        (void)read_payload(p, doc);
        p.done();
      });
  EXPECT_THAT(
      errors,
      ElementsAre(
          EndsWith("/bad-payload-file.yaml:2:10: mass_kg: expected a positive number, got -3"),
          EndsWith("/holder.yaml:2:1: x: unknown key 'x' (expected one of 'payload')")));
}

TEST(PayloadReader, AMissingReferencedFileIsOneErrorAtTheFileKey) {
  const auto errors = errors_of("missing-ref.yaml", "payload: {file: ../no/such-payload.yaml}\n",
                                [](Map& root, Document& doc) {
                                  Map p = root.map("payload");
                                  (void)read_payload(p, doc);
                                  p.done();
                                });
  ASSERT_EQ(errors.size(), 1u) << errors[1];
  EXPECT_THAT(errors[0],
              ::testing::MatchesRegex(".*/missing-ref\\.yaml:1:17: payload\\.file: cannot open "
                                      "'.*/no/such-payload\\.yaml' \\(no such file\\)"));
}

}  // namespace
}  // namespace moth::hil::config
