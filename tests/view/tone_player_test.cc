#include "clever/view/tone_player.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

namespace clever::view {
namespace {

TEST(TonePlayer, ADeviceThatDoesNotExistIsNoPlayerWithTheReason) {
  std::string why;
  EXPECT_EQ(TonePlayer::Open(&why, "no_such_device_of_clever"), nullptr);
  EXPECT_NE(why.find("no_such_device_of_clever"), std::string::npos) << why;
}

// ALSA's "null" device takes samples and discards them: the player queues the tone in wall time
// (50 ms of silence first, then about what the clock gave).
TEST(TonePlayer, QueuesTheToneInWallTimeOnAlsasNullDevice) {
  std::string why;
  const auto player = TonePlayer::Open(&why, "null");
  if (!player) GTEST_SKIP() << why;
  for (int i = 0; i < 10; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    player->Play(600.0, 0.5);
  }
  player->Silence();
  // 2400 samples of silence and 10 x 20 ms (at least 9600 samples: sleeps are never shorter).
  EXPECT_GE(player->frames_written(), 2400 + 9600);
  EXPECT_LT(player->frames_written(), 2400 + 10 * 4800);  // each chunk at most kMaxChunk_s
}

}  // namespace
}  // namespace clever::view
