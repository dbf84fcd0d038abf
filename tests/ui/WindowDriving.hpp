#pragma once
// Driving the main window in the QTest GUI tests as a user does: answering its questions and
// closing it during a run.
#include <QApplication>
#include <QMessageBox>
#include <QPushButton>
#include <QTest>
#include <QTimer>

#include <cstddef>

#include "ui/MainWindow.hpp"

namespace sailtank::windowdriving {

// Closes the question Qt shows next (a blocking QMessageBox, not an error dialog) with `button`.
inline void answerNextMessageBox(QMessageBox::StandardButton button) {
    QTimer::singleShot(100, [button] {
        for (QWidget* w : QApplication::topLevelWidgets())
            if (auto* box = qobject_cast<QMessageBox*>(w); box && box->isVisible() && box->objectName() != "errorDialog")
                box->button(button)->click();
    });
}

// Once the run under way in `w` has `samples` steps in its history, closes the window answering
// Save: the session is saved with the run's restart state, and the run stopped. Check
// QTest::currentTestFailed() after it.
inline void closeSavingDuringTheRun(MainWindow& w, std::size_t samples, int timeout_ms = 30000) {
    QTRY_VERIFY_WITH_TIMEOUT(w.history().size() >= samples, timeout_ms);
    answerNextMessageBox(QMessageBox::Save);
    QVERIFY(w.close());
    QTRY_COMPARE(w.runState(), RunController::State::Stopped);
    QTest::qWait(100);  // every step the worker took has reached the window
}

}  // namespace sailtank::windowdriving
