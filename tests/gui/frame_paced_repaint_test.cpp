// Overlay repaints ride along with camera frames (widgets/frame_paced_repaint.h): while frames
// arrive, overlay changes between two frames cost no draw of their own; without frames they are
// drawn at once, and a change is never left undrawn for longer than about one frame period.
#include "widgets/frame_paced_repaint.h"

#include <QtTest>

class FramePacedRepaintTest : public QObject {
  Q_OBJECT
 private slots:
  void without_frames_an_overlay_change_is_drawn_at_once() {
    QObject owner;
    int draws = 0;
    bath::FramePacedRepaint repaint(&owner, [&draws] { ++draws; });
    repaint.overlayChanged();
    QCOMPARE(draws, 1);
  }

  void while_frames_arrive_changes_between_them_are_drawn_with_the_next_frame() {
    QObject owner;
    int draws = 0;
    bath::FramePacedRepaint repaint(&owner, [&draws] { ++draws; });
    repaint.frameDrawn();
    QCOMPARE(draws, 1);
    repaint.overlayChanged();
    repaint.overlayChanged();
    repaint.overlayChanged();
    QCOMPARE(draws, 1);  // nothing drawn yet: the next frame takes them
    QTest::qWait(10);
    repaint.frameDrawn();
    QCOMPARE(draws, 2);
    QTest::qWait(80);  // past the longest wait: the frame took the changes, no extra draw comes
    QCOMPARE(draws, 2);
  }

  void a_change_with_no_next_frame_is_drawn_within_a_frame_period() {
    QObject owner;
    int draws = 0;
    bath::FramePacedRepaint repaint(&owner, [&draws] { ++draws; });
    repaint.frameDrawn();
    repaint.overlayChanged();
    QCOMPARE(draws, 1);
    QTRY_COMPARE_WITH_TIMEOUT(draws, 2, 500);
  }

  void after_frames_stop_changes_are_drawn_at_once_and_user_actions_always_are() {
    QObject owner;
    int draws = 0;
    bath::FramePacedRepaint repaint(&owner, [&draws] { ++draws; });
    repaint.frameDrawn();
    repaint.now();
    QCOMPARE(draws, 2);
    QTest::qWait(200);  // no frame for longer than a live camera leaves between two
    repaint.overlayChanged();
    QCOMPARE(draws, 3);
  }
};

QTEST_MAIN(FramePacedRepaintTest)
#include "frame_paced_repaint_test.moc"
