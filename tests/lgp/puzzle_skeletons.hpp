#pragma once
// Hand-written skeletons of the puzzles (the solutions the puzzles were designed for), shared
// by the symbolic and the physical integration tests.
#include <string>
#include <vector>

namespace corvid::lgp::testing {

struct PuzzleSkeleton {
  std::string dir;       ///< under problems/
  std::string skeleton;
};

inline const std::vector<PuzzleSkeleton>& puzzleSkeletons() {
  static const std::vector<PuzzleSkeleton> all = {
      {"rss18/p1", "(grasp gripperR stick) (push stickTip redBall table) (grasp gripperL redBall)"},
      {"rss18/p2", "(grasp gripperR stick) (push stick redBall table) (grasp gripperL redBall)"},
      {"rss18/p3", "(grasp gripperR stick1) (push stick1 redBall table) (grasp gripperL redBall)"},
      {"rss18/p4", "(grasp gripperL blueBall) (throw gripperL blueBall) (sit blueBall bucket)"},
      {"rss18/p5", "(grasp gripperR box) (throw gripperR box) (hitSlide box blueBall table) "
                   "(sit blueBall bucket)"},
      {"rss18/p6", "(grasp gripperR stick2) (hitSlide stickTip2 stick table) (grasp gripperL stick) "
                   "(hitSlide stickTip redBall table) (place gripperR stick2 table) "
                   "(grasp gripperR redBall)"},
      {"puzzles/relay-throw", "(grasp gripperL blueBall) (handover gripperL blueBall gripperR) "
                              "(throw gripperR blueBall) (sit blueBall bucket)"},
      {"puzzles/push-to-pad", "(grasp gripperR stick) (push stick box table) (sit box pad)"},
  };
  return all;
}

}  // namespace corvid::lgp::testing
