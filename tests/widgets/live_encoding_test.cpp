// LiveEncoding: a new original of the session is encoded with the panel's options and the result
// becomes the session's outcome; a panel change re-encodes; an outcome the session refuses is
// reported and not shown.
#include <QSignalBlocker>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>

#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/encode_panel.h"
#include "famc/widgets/live_encoding.h"
#include "gui_test_support.h"

using famc::widgets::EncodeController;
using famc::widgets::EncodePanel;
using famc::widgets::InspectionSession;
using famc::widgets::LiveEncoding;

class LiveEncodingTest : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<const famc::Animation> sphere_ =
      famc::testing::Shared(famc::testing::MakeRipplingSphere(10, 14, 6));

  // Waits for the session's outcome to satisfy `done`.
  template <typename Done>
  static bool WaitForOutcome(const InspectionSession& session, Done done) {
    return QTest::qWaitFor([&] { return session.outcome() && done(*session.outcome()); }, 60000);
  }

 private slots:
  void aNewOriginalIsEncodedIntoTheSession() {
    InspectionSession session;
    EncodePanel panel;
    famc::EncoderOptions options = panel.options();
    options.qr = 7;
    panel.setOptions(options);
    LiveEncoding live(&session, &panel);
    QSignalSpy outcomes(&session, &InspectionSession::outcomeChanged);
    QVERIFY(session.setOriginal(sphere_).ok());
    QVERIFY(WaitForOutcome(session, [](const auto&) { return true; }));
    QCOMPARE(outcomes.count(), 1);
    QCOMPARE(session.outcome(), live.controller()->lastResult());
    QCOMPARE(session.outcome()->options.qr, 7);
    QVERIFY(session.showsOutcome());
    QCOMPARE(session.decoded()->vertex_count, sphere_->vertex_count);
  }

  void aPanelChangeReencodes() {
    InspectionSession session;
    EncodePanel panel;
    LiveEncoding live(&session, &panel);
    QVERIFY(session.setOriginal(sphere_).ok());
    QVERIFY(WaitForOutcome(session, [](const auto&) { return true; }));
    const auto first = session.outcome();
    const int qr = first->options.qr - 3;
    panel.qrSlider()->setValue(qr);  // a user change emits optionsChanged
    QVERIFY(WaitForOutcome(session, [qr](const auto& o) { return o.options.qr == qr; }));
    QVERIFY(session.outcome() != first);
    QVERIFY(session.outcome()->bytes != first->bytes);
  }

  void anOutcomeTheSessionRefusesIsReported() {
    InspectionSession session;
    EncodePanel panel;
    LiveEncoding live(&session, &panel);
    QSignalSpy rejected(&live, &LiveEncoding::outcomeRejected);
    QVERIFY(session.setOriginal(sphere_).ok());  // the encode of the sphere starts
    {
      // Swap the original behind the live encoder's back: the sphere's result no longer fits.
      const QSignalBlocker blocker(&session);
      QVERIFY(session.setOriginal(famc::testing::Shared(famc::testing::MakeRipplingSphere(6, 8, 6)))
                  .ok());
    }
    QVERIFY(rejected.wait(60000));
    QVERIFY(rejected.at(0).at(0).toString().contains("vertices"));
    QVERIFY(session.outcome() == nullptr);
  }
};

QTEST_MAIN(LiveEncodingTest)
#include "live_encoding_test.moc"
