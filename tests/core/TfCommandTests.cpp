// The tissue vocabulary, the command grammar and what each command does (core/TissueVocabulary.h,
// core/TfCommand.h, core/TfCommandEffect.h).
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/TfCommand.h>
#include <ShapeTF/core/TfCommandEffect.h>
#include <ShapeTF/core/TissueVocabulary.h>
#include <ShapeTF/core/TrapezoidEditing.h>
#include <ShapeTF/core/TrapezoidValidity.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace shapetf;

namespace {

// The CTA_1 TF of the thesis (iv/tf/cta_01.iv) in plain C++.
TransferFunction cta01() {
  TransferFunction tf;
  Trapezoid bone;
  bone.lowerLeft = 0.4662f, bone.lowerRight = 1.0f, bone.upperLeft = 0.5451f, bone.upperRight = 1.0f;
  bone.height = 1.0f, bone.isSimple = true, bone.tissue = "bone";
  Trapezoid vessels;
  vessels.lowerLeft = 0.2801f, vessels.lowerRight = 0.3051f, vessels.upperLeft = 0.2894f, vessels.upperRight = 0.3005f;
  vessels.height = 0.2274f, vessels.tissue = "vessels";
  tf.trapezoids = {bone, vessels};
  return tf;
}

TfCommand parsed(const std::string& text) {
  const TfParseResult r = parseTfCommand(text, TissueVocabulary::builtIn());
  INFO(text << ": " << r.error);
  REQUIRE(r.ok);
  return r.command;
}

TfCommandResult run(const std::string& text, const TransferFunction& tf = cta01()) {
  const TfCommandResult r = applyTfCommand(tf, parsed(text), &tf);
  INFO(r.message);
  REQUIRE(r.ok);
  for (const auto& t : r.tf.trapezoids) CHECK(isValid(t));
  return r;
}

} // namespace

TEST_CASE("vocabulary: the shipped file is the built-in one and maps the issue's synonyms", "[semantic]") {
  CHECK(shapetf::test::readTextFile(shapetf::test::sourcePath("iv/tissues.vocab")) == TissueVocabulary::builtInText());
  const TissueVocabulary v = TissueVocabulary::builtIn();
  auto meaning = [&](const std::string& phrase) {
    std::istringstream in(phrase);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    std::string tissue;
    return v.match(words, 0, &tissue) == words.size() ? tissue : std::string("?");
  };
  for (const char* s : {"vessels", "arteries", "contrast", "aneurysm", "vessel", "blood vessels"}) CHECK(meaning(s) == "vessels");
  for (const char* s : {"bone", "skull", "bones"}) CHECK(meaning(s) == "bone");
  for (const char* s : {"brain", "soft tissue", "brain tissue"}) CHECK(meaning(s) == "brain");
  CHECK(meaning("liver") == "?");
}

TEST_CASE("vocabulary: bad files are refused naming the line, user tissues extend it", "[semantic]") {
  CHECK_THROWS_WITH(TissueVocabulary::parse("bone = skull\nvessels = skull\n", "my.vocab"),
                    Catch::Contains("my.vocab line 2") && Catch::Contains("\"skull\" already means \"bone\""));
  CHECK_THROWS_WITH(TissueVocabulary::parse("bone = more\n", "f"), Catch::Contains("word of the command grammar"));
  CHECK_THROWS_WITH(TissueVocabulary::parse("two words = x\n", "f"), Catch::Contains("line 1"));
  CHECK_THROWS_WITH(TissueVocabulary::parse("bone = sk@ll\n", "f"), Catch::Contains("sk@ll"));
  CHECK_THROWS_WITH(TissueVocabulary::fromFile("/nonexistent/x.vocab"), Catch::Contains("/nonexistent/x.vocab"));
  TissueVocabulary v = TissueVocabulary::parse("# comment\n\nBone = Skull  # trailing\nbone = cranium\n", "f");
  REQUIRE(v.names() == std::vector<std::string>{"bone"});
  CHECK(v.entries()[0].phrases.size() == 3);
  CHECK(v.addTissue("Liver"));
  CHECK_FALSE(v.addTissue("skull")); // already a synonym of bone
  CHECK_FALSE(v.addTissue("more"));
  CHECK(parseTfCommand("sharpen the liver", v).command.tissue == "liver");
  CHECK(parseTfCommand("sharpen the cranium", v).command.tissue == "bone");
}

TEST_CASE("grammar: every verb, with its forms", "[semantic]") {
  struct Case {
    const char* text;
    TfVerb verb;
    const char* tissue;
  };
  const Case cases[] = {
      {"show the bone", TfVerb::Show, "bone"},
      {"hide vessels", TfVerb::Hide, "vessels"},
      {"make the vessels more opaque", TfVerb::MoreOpaque, "vessels"},
      {"make the vessels less transparent", TfVerb::MoreOpaque, "vessels"},
      {"make the brain tissue more transparent", TfVerb::LessOpaque, "brain"},
      {"make bone less opaque", TfVerb::LessOpaque, "bone"},
      {"Try to sharpen the vessels.", TfVerb::Sharpen, "vessels"},
      {"make the arteries sharper", TfVerb::Sharpen, "vessels"},
      {"soften the skull", TfVerb::Soften, "bone"},
      {"make bone softer please", TfVerb::Soften, "bone"},
      {"widen the contrast", TfVerb::Widen, "vessels"},
      {"make the aneurysm wider", TfVerb::Widen, "vessels"},
      {"narrow the vessels", TfVerb::Narrow, "vessels"},
      {"make the vessels narrower", TfVerb::Narrow, "vessels"},
      {"shift bone up", TfVerb::ShiftUp, "bone"},
      {"move the vessels down", TfVerb::ShiftDown, "vessels"},
      {"please shift up the bone", TfVerb::ShiftUp, "bone"},
      {"reset the vessels", TfVerb::Reset, "vessels"},
      {"restore bone", TfVerb::Reset, "bone"},
  };
  for (const auto& c : cases) {
    const TfCommand cmd = parsed(c.text);
    INFO(c.text);
    CHECK(cmd.verb == c.verb);
    CHECK(cmd.tissue == c.tissue);
    CHECK_FALSE(cmd.allTissues);
  }
  for (const char* all : {"reset", "reset all", "hide everything", "show all tissues", "sharpen all the tissues"}) {
    INFO(all);
    CHECK(parsed(all).allTissues);
  }
}

TEST_CASE("grammar: every amount", "[semantic]") {
  CHECK(parsed("sharpen vessels").amount.kind == TfAmountKind::Default);
  CHECK(parsed("sharpen vessels slightly").amount.kind == TfAmountKind::Slightly);
  CHECK(parsed("slightly sharpen vessels").amount.kind == TfAmountKind::Slightly);
  CHECK(parsed("make the vessels a little more opaque").amount.kind == TfAmountKind::ALittle);
  CHECK(parsed("make the vessels a bit more opaque").amount.kind == TfAmountKind::ALittle);
  CHECK(parsed("make the vessels much more opaque").amount.kind == TfAmountKind::Much);
  CHECK(parsed("soften bone a lot").amount.kind == TfAmountKind::Much);
  const TfCommand pct = parsed("make the vessels more opaque by 30%");
  CHECK(pct.amount.kind == TfAmountKind::Percent);
  CHECK(pct.amount.value == 30.0);
  CHECK(parsed("widen vessels 12.5 percent").amount.value == 12.5);
  const TfCommand hu = parsed("shift bone up 50 HU");
  CHECK(hu.verb == TfVerb::ShiftUp);
  CHECK(hu.amount.kind == TfAmountKind::DataUnits);
  CHECK(hu.amount.value == 50.0);
  CHECK(parsed("shift bone down by 20hu").amount.value == 20.0);
  CHECK(relativeAmount({TfAmountKind::Slightly, 0}) == 0.10);
  CHECK(relativeAmount({TfAmountKind::ALittle, 0}) == 0.20);
  CHECK(relativeAmount({TfAmountKind::Default, 0}) == 0.25);
  CHECK(relativeAmount({TfAmountKind::Much, 0}) == 0.50);
  CHECK(shiftAmount({TfAmountKind::Default, 0}) == 50.0);
  CHECK(shiftAmount({TfAmountKind::Much, 0}) == 100.0);
}

TEST_CASE("grammar: every synonym of the vocabulary names its tissue", "[semantic]") {
  const TissueVocabulary v = TissueVocabulary::builtIn();
  for (const auto& e : v.entries()) {
    for (const auto& phrase : e.phrases) {
      std::string text = "sharpen the";
      for (const auto& w : phrase) text += " " + w;
      const TfParseResult r = parseTfCommand(text, v);
      INFO(text << ": " << r.error);
      REQUIRE(r.ok);
      CHECK(r.command.tissue == e.name);
    }
  }
}

TEST_CASE("grammar: malformed commands name what is wrong", "[semantic]") {
  const TissueVocabulary v = TissueVocabulary::builtIn();
  auto error = [&](const std::string& text) {
    const TfParseResult r = parseTfCommand(text, v);
    INFO(text);
    CHECK_FALSE(r.ok);
    return r.error;
  };
  CHECK_THAT(error("frobnicate the vessels"), Catch::Contains("\"frobnicate\" is not a verb"));
  CHECK_THAT(error("sharpen the livers"), Catch::Contains("not understood: \"livers\""));
  CHECK_THAT(error("make the vessels"), Catch::Contains("\"make\" needs more/less opaque"));
  CHECK_THAT(error("shift bone 50 HU"), Catch::Contains("needs a direction"));
  CHECK_THAT(error("sharpen bone up"), Catch::Contains("takes no direction"));
  CHECK_THAT(error("sharpen"), Catch::Contains("no tissue named"));
  CHECK_THAT(error("sharpen bone vessels"), Catch::Contains("two tissues"));
  CHECK_THAT(error("sharpen bone slightly much"), Catch::Contains("two amounts"));
  CHECK_THAT(error("hide bone slightly"), Catch::Contains("\"hide\" takes no amount"));
  CHECK_THAT(error("make bone more opaque by 50 HU"), Catch::Contains("not HU"));
  CHECK_THAT(error("shift bone up 10%"), Catch::Contains("not a percentage"));
  CHECK_THAT(error("widen bone 150%"), Catch::Contains("outside (0, 100]"));
  CHECK_THAT(error("widen bone 0 HU"), Catch::Contains("not positive"));
  CHECK_THAT(error("widen bone 50"), Catch::Contains("needs a unit"));
  CHECK_THAT(error("sharpen bone by"), Catch::Contains("\"by\" is not followed by an amount"));
  CHECK_THAT(error("sharpen bone more"), Catch::Contains("\"more\""));
  CHECK_THAT(error(""), Catch::Contains("empty"));
  CHECK_THAT(error("make bone more opaque sharper"), Catch::Contains("two comparatives"));
}

TEST_CASE("grammar: 100 random malformed commands are all refused", "[semantic]") {
  const TissueVocabulary v = TissueVocabulary::builtIn();
  const std::vector<std::string> valid = {"sharpen the vessels", "make bone more opaque", "shift bone up 50 HU",
                                          "widen the arteries by 20%", "hide the skull", "soften vessels slightly"};
  const std::vector<std::string> junk = {"banana", "42", "@", "hu%", "moore", "opaque-ish", "1e5", "-3", "vessles", "the the"};
  std::mt19937 rng(17);
  int refused = 0;
  for (int i = 0; i < 100; ++i) {
    std::string text = valid[rng() % valid.size()];
    std::vector<std::string> words;
    std::istringstream in(text);
    for (std::string w; in >> w;) words.push_back(w);
    switch (i % 4) {
    case 0: words.insert(words.begin() + static_cast<long>(rng() % (words.size() + 1)), junk[rng() % junk.size()]); break;
    case 1: words[0] = junk[rng() % junk.size()]; break;           // no verb
    case 2: words.resize(1); break;                                // a verb alone
    case 3: words.push_back(words.back()); words.push_back("up"); break; // a slot twice and a stray direction
    }
    text.clear();
    for (const auto& w : words) text += (text.empty() ? "" : " ") + w;
    const TfParseResult r = parseTfCommand(text, v);
    INFO(text);
    CHECK_FALSE(r.ok);
    CHECK_FALSE(r.error.empty());
    refused += r.ok ? 0 : 1;
  }
  CHECK(refused == 100);
}

TEST_CASE("effects: opacity, exact values on CTA_1", "[semantic]") {
  CHECK(run("make the vessels more opaque").tf.trapezoids[1].height == Approx(0.2274 + 0.25 * (1 - 0.2274)));
  CHECK(run("make the vessels less opaque").tf.trapezoids[1].height == Approx(0.2274 * 0.75));
  CHECK(run("make the vessels much more transparent").tf.trapezoids[1].height == Approx(0.2274 * 0.5));
  CHECK(run("make the vessels more opaque by 100%").tf.trapezoids[1].height == 1.0f);
  const TfCommandResult full = run("make the bone more opaque");
  CHECK(full.tf.trapezoids[0].height == 1.0f);
  CHECK_THAT(full.message, Catch::Contains("already fully opaque"));
  // Only the named tissue changes.
  CHECK(run("make the vessels more opaque").tf.trapezoids[0] == cta01().trapezoids[0]);
}

TEST_CASE("effects: slopes, window and shift, exact values on CTA_1", "[semantic]") {
  const Trapezoid v = cta01().trapezoids[1];
  const Trapezoid s = run("sharpen the vessels").tf.trapezoids[1];
  CHECK(s.upperLeft == v.upperLeft);
  CHECK(s.upperRight == v.upperRight);
  CHECK(s.upperLeft - s.lowerLeft == Approx(0.75 * (v.upperLeft - v.lowerLeft)));
  CHECK(s.lowerRight - s.upperRight == Approx(0.75 * (v.lowerRight - v.upperRight)));
  const Trapezoid soft = run("soften the vessels by 40 HU").tf.trapezoids[1];
  CHECK(soft.upperLeft - soft.lowerLeft == Approx(v.upperLeft - v.lowerLeft + 40.0 / 4096));
  const Trapezoid w = run("widen the vessels by 20%").tf.trapezoids[1];
  const double c = 0.5 * (v.lowerLeft + v.lowerRight);
  CHECK(w.lowerLeft == Approx(c + (v.lowerLeft - c) * 1.2));
  CHECK(w.upperRight == Approx(c + (v.upperRight - c) * 1.2));
  const Trapezoid n = run("narrow the vessels by 50 HU").tf.trapezoids[1];
  CHECK((n.lowerRight - n.lowerLeft) * 4096 == Approx((v.lowerRight - v.lowerLeft) * 4096 - 50).margin(1e-3));
  const Trapezoid up = run("shift bone up 50 HU").tf.trapezoids[0];
  CHECK(up.lowerLeft == Approx(0.4662 + 50.0 / 4096));
  CHECK(up.upperLeft == Approx(0.5451 + 50.0 / 4096));
  CHECK(up.upperRight == 1.0f);
  CHECK(up.lowerRight == 1.0f);
  const Trapezoid down = run("shift the vessels down").tf.trapezoids[1];
  CHECK(down.lowerRight == Approx(v.lowerRight - 50.0 / 4096));
  // Limits stop the change and say so.
  const TfCommandResult far = run("shift the vessels down 5000 HU");
  CHECK(far.tf.trapezoids[1].lowerLeft == 0.0f);
  CHECK_THAT(far.message, Catch::Contains("shift stopped at the start of the data range"));
  const TfCommandResult step = run("sharpen vessels 500 HU");
  CHECK(step.tf.trapezoids[1].lowerLeft == v.upperLeft);
  CHECK_THAT(step.message, Catch::Contains("zero width"));
  const TfCommandResult wide = run("widen bone 100%");
  CHECK(wide.tf.trapezoids[0].lowerLeft == 0.0f);
  CHECK_THAT(wide.message, Catch::Contains("widening stopped"));
}

TEST_CASE("effects: show, hide, reset and tissues the TF lacks", "[semantic]") {
  CHECK_FALSE(run("hide the bone").tf.trapezoids[0].active);
  CHECK(run("hide the bone").tf.trapezoids[1].active);
  CHECK_THAT(run("show the bone").message, Catch::Contains("already shown"));
  const TransferFunction start = cta01();
  TransferFunction edited = run("sharpen vessels much").tf;
  edited = applyTfCommand(edited, parsed("hide all"), &start).tf;
  const TfCommandResult back = applyTfCommand(edited, parsed("reset the vessels"), &start);
  REQUIRE(back.ok);
  CHECK(back.tf.trapezoids[1] == start.trapezoids[1]);
  CHECK_FALSE(back.tf.trapezoids[0].active);
  CHECK(applyTfCommand(edited, parsed("reset"), &start).tf.trapezoids == start.trapezoids);
  CHECK_FALSE(applyTfCommand(start, parsed("reset"), nullptr).ok);
  const TfCommandResult missing = applyTfCommand(start, parsed("sharpen the brain"), &start);
  CHECK_FALSE(missing.ok);
  CHECK_THAT(missing.message, Catch::Contains("its tissues: bone, vessels"));
  CHECK(missing.tf.trapezoids == start.trapezoids);
}

TEST_CASE("effects: every verb keeps random valid TFs valid", "[semantic]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const char* commands[] = {"make all more opaque much", "make all less opaque", "sharpen all by 100%", "soften all much",
                            "soften all 4000 HU", "widen all 100%", "narrow all 100%", "widen all 3000 HU",
                            "narrow all 5000 HU", "shift all up 4000 HU", "shift all down 4000 HU", "shift all up slightly"};
  for (int i = 0; i < 50; ++i) {
    TransferFunction tf;
    for (int k = 0; k < 3; ++k) {
      float p[4] = {u(rng), u(rng), u(rng), u(rng)};
      std::sort(p, p + 4);
      Trapezoid t;
      t.lowerLeft = p[0], t.upperLeft = p[1], t.upperRight = p[2], t.lowerRight = p[3], t.height = u(rng);
      if (k == 2) t = toRamp(t);
      tf.trapezoids.push_back(t);
    }
    for (const char* c : commands) run(c, tf);
  }
}
