// famc/widgets/live_encoding.h: the inspector's live re-encode loop.
//
// Ties the Encode dock (EncodePanel), an EncodeController (owned) and an InspectionSession: a new
// original of the session is encoded at once with the panel's options (or its target rate), every
// user change of the panel requests a re-encode (the newest wins), and every finished encode
// becomes the session's outcome. While the rate control ran, the panel is shown the parameters it
// chose. An outcome the session refuses is reported by outcomeRejected(); a failed encode keeps
// the session's outcome (the controller's encodeFailed). GUI thread only.
#pragma once

#include <QObject>
#include <QString>

namespace famc::widgets {

class EncodeController;
class EncodePanel;
class InspectionSession;

class LiveEncoding : public QObject {
  Q_OBJECT

 public:
  // `session` and `panel` are not owned and must outlive this object.
  LiveEncoding(InspectionSession* session, EncodePanel* panel, QObject* parent = nullptr);

  EncodeController* controller() const { return controller_; }

 signals:
  // `message`: why the session did not take the finished outcome (the Status text).
  void outcomeRejected(const QString& message);

 private:
  void OnOriginalChanged();
  void OnResultReady();

  InspectionSession* session_;
  EncodePanel* panel_;
  EncodeController* controller_;
};

}  // namespace famc::widgets
