// The browser's messages: what each kind carries, and that anything else is refused with a
// reason (so the server drops it whole); the token; the status JSON's escaping.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "serve/protocol.hpp"
#include "serve/status.hpp"

using namespace rbcx::serve;

TEST(Protocol, EachKindCarriesItsFields) {
  auto m = parse_message("m 10.5 20", 1280, 720);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->kind, InputEvent::Kind::move);
  EXPECT_FLOAT_EQ(m->x, 10.5f);
  EXPECT_FLOAT_EQ(m->y, 20.0f);
  auto d = parse_message("d 1 2 1", 1280, 720);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->kind, InputEvent::Kind::down);
  EXPECT_EQ(d->button, 1);
  auto u = parse_message("u 1 2 0", 1280, 720);
  ASSERT_TRUE(u);
  EXPECT_EQ(u->kind, InputEvent::Kind::up);
  auto w = parse_message("w -1.5", 1280, 720);
  ASSERT_TRUE(w);
  EXPECT_FLOAT_EQ(w->wheel, -1.5f);
  auto k = parse_message("k Enter 1", 1280, 720);
  ASSERT_TRUE(k);
  EXPECT_EQ(k->key, Key::enter);
  EXPECT_TRUE(k->pressed);
  auto t = parse_message("t 0.5 x", 1280, 720);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->text, "0.5 x");
}

TEST(Protocol, MalformedOversizedAndUnknownMessagesAreRefusedWithAReason) {
  for (const char* bad : {"", "x", "hello", "m", "m 1", "m 1 2 3", "m 1  2", "m 1 2 ", "m nan 2", "m inf 2", "m 1e9 2",
                          "m -100 2", "m 1 800", "d 1 2", "d 1 2 3", "d 1 2 x", "u 1 2 10", "w", "w 1000", "w 1 2",
                          "k Enter", "k Enter 2", "k NoSuchKey 1", "t ", "t \x01", "M 1 2"}) {
    std::string why;
    EXPECT_FALSE(parse_message(bad, 1280, 720, &why)) << "'" << bad << "'";
    EXPECT_FALSE(why.empty()) << "'" << bad << "' refused without a reason";
  }
  std::string why;
  EXPECT_FALSE(parse_message("t " + std::string(40, 'a'), 1280, 720, &why));
  EXPECT_FALSE(parse_message(std::string(65, 'm'), 1280, 720, &why));
  EXPECT_NE(why.find("64"), std::string::npos) << why;
}

TEST(Protocol, TokensAreRandomAndComparedWhole) {
  std::set<std::string> seen;
  for (int i = 0; i < 20; ++i) {
    const std::string t = new_token();
    ASSERT_EQ(t.size(), 32u);
    EXPECT_EQ(t.find_first_not_of("0123456789abcdef"), std::string::npos);
    seen.insert(t);
  }
  EXPECT_EQ(seen.size(), 20u);
  const std::string t = new_token();
  EXPECT_TRUE(token_matches(t, t));
  EXPECT_FALSE(token_matches(t.substr(0, 31), t));
  EXPECT_FALSE(token_matches("", t));
  std::string other = t;
  other[31] = other[31] == 'a' ? 'b' : 'a';
  EXPECT_FALSE(token_matches(other, t));
}

TEST(Status, JsonEscapesTextAndWritesNonFiniteAsNull) {
  EXPECT_EQ(json_string("a\"b\\c\n"), "\"a\\\"b\\\\c\\u000a\"");
  LiveStatus s;
  s.notice = "refused: G = \"9\"";
  s.t_star = NAN;
  s.stages = {"spread", "move"};
  s.schedule = "pipelined";
  s.effects = {{"shear", true}};
  const std::string j = to_json(s);
  EXPECT_NE(j.find("\"t_star\":null"), std::string::npos) << j;
  EXPECT_NE(j.find("\"notice\":\"refused: G = \\\"9\\\"\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"stages\":[\"spread\",\"move\"]"), std::string::npos) << j;
  EXPECT_NE(j.find("\"schedule\":\"pipelined\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"effects\":{\"shear\":true}"), std::string::npos) << j;
}
