#include "cpg/feedback.hpp"

namespace evocpg::cpg {

PostureSignals posture_signals(const FsrReading& fsr, double robot_mass) {
  const FootPads& left = fsr.left_foot;
  const FootPads& right = fsr.right_foot;
  PostureSignals s;
  s.vertical = left.total() + right.total() - robot_mass * kGravity;
  s.lateral = left.left() - left.right() + right.left() - right.right();
  s.sagittal = (left.front() - left.back()) - (right.front() - right.back());
  return s;
}

CpgFeeds feedback_feeds(const PostureSignals& signals, const FeedbackGains& gains, double y12) {
  const double branch = y12 > 0.0 ? 1.0 : (y12 < 0.0 ? -1.0 : 0.0);
  CpgFeeds feed{};
  feed[0] = branch * gains.k1 * signals.vertical + gains.k2 * signals.lateral;  // eq 17
  feed[1] = -feed[0];                                                           // eq 18
  feed[2] = gains.k3 * signals.sagittal;                                        // eq 19
  feed[3] = -feed[2];                                                           // eq 20
  feed[4] = branch * gains.k4 * signals.vertical + gains.k5 * signals.lateral;  // eq 21
  feed[5] = -feed[4];                                                           // eq 22
  // feed_7 and feed_8 (arm swing) have no feedback pathway in the paper.
  return feed;
}

}  // namespace evocpg::cpg
