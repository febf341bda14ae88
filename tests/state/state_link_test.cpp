// The browser page's links (app/labs/state_link.hpp): #preset= and #state= fragments.
#include "labs/state_link.hpp"

#include <gtest/gtest.h>

#include "labs/state_file.hpp"
#include "state/presets.hpp"

namespace gimbal::labs {
namespace {

// RFC 4648 §10's test vectors, in the URL-safe alphabet and without padding.
TEST(Base64Url, MatchesTheRfcVectors) {
  const std::pair<const char*, const char*> vectors[] = {
      {"", ""},           {"f", "Zg"},          {"fo", "Zm8"},         {"foo", "Zm9v"},
      {"foob", "Zm9vYg"}, {"fooba", "Zm9vYmE"}, {"foobar", "Zm9vYmFy"}};
  for (const auto& [text, encoded] : vectors) {
    EXPECT_EQ(encodeBase64Url(text), encoded);
    EXPECT_EQ(decodeBase64Url(encoded), std::optional<std::string>(text));
  }
}

TEST(Base64Url, UsesTheUrlSafeAlphabet) {
  // 0xFB 0xFF encodes to "+/8" in standard base64, "-_8" here.
  EXPECT_EQ(encodeBase64Url("\xFB\xFF"), "-_8");
  EXPECT_EQ(decodeBase64Url("-_8"), std::optional<std::string>("\xFB\xFF"));
}

TEST(Base64Url, RejectsWhatIsNotBase64Url) {
  EXPECT_FALSE(decodeBase64Url("Zm9v+"));  // the standard alphabet's '+'
  EXPECT_FALSE(decodeBase64Url("Zm9v="));  // padding
  EXPECT_FALSE(decodeBase64Url("Zm9vY"));  // 5 characters: no whole byte in the last one
  EXPECT_FALSE(decodeBase64Url("@@@"));
}

TEST(StateLink, RoundTripsEveryPreset) {
  for (const std::string& name : presetNames()) {
    SCOPED_TRACE(name);
    const AppState state = labs::stateFromJson(presetJson(name), AppState{});
    const std::optional<AppState> back = stateFromFragment("#" + stateFragment(state), AppState{});
    ASSERT_TRUE(back);
    EXPECT_EQ(labs::stateToJson(*back), labs::stateToJson(state));
  }
}

TEST(StateLink, OpensAPresetByName) {
  const std::optional<AppState> linked = stateFromFragment("preset=gunner-80", AppState{});
  ASSERT_TRUE(linked);
  EXPECT_EQ(labs::stateToJson(*linked),
            labs::stateToJson(labs::stateFromJson(presetJson("gunner-80"), AppState{})));
}

TEST(StateLink, TheLessonFilePartComesApartFromTheScenesInEitherOrder) {
  const FragmentParts both = splitFragment("#preset=gunner-80&lessons=my%20lessons.toml");
  EXPECT_EQ(both.scene, "preset=gunner-80");
  EXPECT_EQ(both.lessons, "my%20lessons.toml");
  const FragmentParts first = splitFragment("lessons=a/b.toml&state=eyJ9");
  EXPECT_EQ(first.scene, "state=eyJ9");
  EXPECT_EQ(first.lessons, "a/b.toml");
  const FragmentParts alone = splitFragment("#lessons=x.toml");
  EXPECT_EQ(alone.scene, "");
  EXPECT_EQ(alone.lessons, "x.toml");
  EXPECT_EQ(stateFromFragment(alone.scene, AppState{}), std::nullopt);
  const FragmentParts none = splitFragment("#preset=gunner-25");
  EXPECT_EQ(none.scene, "preset=gunner-25");
  EXPECT_EQ(none.lessons, "");
  // Two scenes stay together, for stateFromFragment to refuse.
  EXPECT_EQ(splitFragment("preset=a&preset=b").scene, "preset=a&preset=b");
  EXPECT_THROW(stateFromFragment("preset=a&preset=b", AppState{}), PresetError);
}

TEST(StateLink, AnEmptyFragmentAsksForNothing) {
  EXPECT_FALSE(stateFromFragment("", AppState{}));
  EXPECT_FALSE(stateFromFragment("#", AppState{}));
}

TEST(StateLink, BadFragmentsThrowWithAOneLineReason) {
  const std::string notJson = stateFragment(AppState{}).substr(0, 20);  // cut mid-JSON
  const std::string wrongType = "state=" + encodeBase64Url(R"({"scene": 42})");
  const std::string outOfRange = "state=" + encodeBase64Url(R"({"gunner": {"elevation": 1e999}})");
  for (const std::string& fragment :
       {std::string("state=@@@"), notJson, wrongType, outOfRange, std::string("zoom=3")}) {
    SCOPED_TRACE(fragment);
    try {
      stateFromFragment(fragment, AppState{});
      ADD_FAILURE() << "accepted";
    } catch (const StateError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(stateFromFragment("preset=no-such-preset", AppState{}), PresetError);
}

}  // namespace
}  // namespace gimbal::labs
