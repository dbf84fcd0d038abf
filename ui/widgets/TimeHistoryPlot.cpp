#include "ui/widgets/TimeHistoryPlot.hpp"

#include <QFile>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sailtank {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `count` ticks over `span`.
double tickStep(double span, int count) {
    const double raw = span / std::max(1, count);
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    const double r = raw / power;
    return power * (r < 1.5 ? 1.0 : r < 3.5 ? 2.0 : r < 7.5 ? 5.0 : 10.0);
}

const QColor kCurveColours[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44),
                                QColor(255, 127, 14), QColor(148, 103, 189), QColor(140, 86, 75)};

}  // namespace

TimeHistoryPlot::TimeHistoryPlot(QWidget* parent) : QWidget(parent) {
    setMinimumSize(320, 160);
    setBackgroundRole(QPalette::Base);
    setAutoFillBackground(true);
}

void TimeHistoryPlot::addSample(double time_s, const std::vector<std::pair<QString, double>>& values) {
    times_.push_back(time_s);
    for (auto& column : columns_) column.push_back(kNaN);
    for (const auto& [name, value] : values) {
        int index = static_cast<int>(names_.indexOf(name));
        if (index < 0) {
            names_.append(name);
            columns_.emplace_back(times_.size(), kNaN);
            index = static_cast<int>(names_.size()) - 1;
        }
        columns_[static_cast<std::size_t>(index)].back() = value;
    }
    update();
}

void TimeHistoryPlot::clear() {
    names_.clear();
    times_.clear();
    columns_.clear();
    cursor_.reset();
    update();
}

void TimeHistoryPlot::setCursorTime(std::optional<double> time_s) {
    cursor_ = time_s;
    update();
}

void TimeHistoryPlot::exportPng(const QString& file) {
    if (!grab().save(file, "PNG"))
        throw std::runtime_error(file.toStdString() + ": could not write the PNG image");
}

void TimeHistoryPlot::exportCsv(const QString& file) const {
    QFile out(file);
    if (!out.open(QIODevice::WriteOnly | QIODevice::Text | QIODevice::Truncate))
        throw std::runtime_error(file.toStdString() + ": could not be opened for writing");
    QTextStream s(&out);
    s << "time_s";
    for (const QString& name : names_) s << ",\"" << QString(name).replace('"', "\"\"") << '"';
    s << '\n';
    for (std::size_t i = 0; i < times_.size(); ++i) {
        s << QString::number(times_[i], 'g', 17);
        for (const auto& column : columns_) {
            s << ',';
            if (!std::isnan(column[i])) s << QString::number(column[i], 'g', 17);
        }
        s << '\n';
    }
    s.flush();
    if (out.error() != QFileDevice::NoError)
        throw std::runtime_error(file.toStdString() + ": could not be written");
}

void TimeHistoryPlot::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF frame = QRectF(rect()).adjusted(60, 12, -12, -36);
    p.setPen(palette().color(QPalette::Mid));
    p.drawRect(frame);
    if (times_.empty()) {
        p.drawText(frame, Qt::AlignCenter, tr("time histories appear here during a run"));
        return;
    }
    double t0 = times_.front(), t1 = times_.back();
    if (!(t1 > t0)) t1 = t0 + 1.0;
    double v0 = std::numeric_limits<double>::infinity(), v1 = -v0;
    for (const auto& column : columns_)
        for (double v : column)
            if (!std::isnan(v)) {
                v0 = std::min(v0, v);
                v1 = std::max(v1, v);
            }
    if (!(v1 > v0)) {
        v0 -= 1.0;
        v1 += 1.0;
    }
    const double pad = 0.05 * (v1 - v0);
    v0 -= pad;
    v1 += pad;
    auto toScreen = [&](double t, double v) {
        return QPointF(frame.left() + (t - t0) / (t1 - t0) * frame.width(),
                       frame.bottom() - (v - v0) / (v1 - v0) * frame.height());
    };

    // Axes with ticks: time below, values left.
    p.setPen(palette().color(QPalette::Text));
    const double dt = tickStep(t1 - t0, 8);
    for (double t = std::ceil(t0 / dt) * dt; t <= t1 + 1e-9 * dt; t += dt) {
        const QPointF a = toScreen(t, v0);
        p.drawLine(a, a + QPointF(0, 4));
        p.drawText(QRectF(a.x() - 40, a.y() + 4, 80, 16), Qt::AlignCenter, QString::number(t, 'g', 4));
    }
    p.drawText(QRectF(frame.left(), frame.bottom() + 18, frame.width(), 16), Qt::AlignCenter,
               tr("time [s]"));
    const double dv = tickStep(v1 - v0, 5);
    for (double v = std::ceil(v0 / dv) * dv; v <= v1 + 1e-9 * dv; v += dv) {
        const QPointF a = toScreen(t0, v);
        p.drawLine(a, a - QPointF(4, 0));
        p.drawText(QRectF(0, a.y() - 8, frame.left() - 6, 16), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(std::abs(v) < 1e-12 * dv ? 0.0 : v, 'g', 4));
    }

    p.setClipRect(frame);
    for (std::size_t c = 0; c < columns_.size(); ++c) {
        QPainterPath path;
        bool pen = false;
        for (std::size_t i = 0; i < times_.size(); ++i) {
            const double v = columns_[c][i];
            if (std::isnan(v)) {
                pen = false;
                continue;
            }
            const QPointF q = toScreen(times_[i], v);
            if (pen)
                path.lineTo(q);
            else
                path.moveTo(q);
            pen = true;
        }
        p.setPen(QPen(kCurveColours[c % std::size(kCurveColours)], 1.6));
        p.drawPath(path);
    }
    if (cursor_) {
        p.setPen(QPen(palette().color(QPalette::Text), 1.0, Qt::DashLine));
        const double x = toScreen(*cursor_, v0).x();
        p.drawLine(QPointF(x, frame.top()), QPointF(x, frame.bottom()));
    }
    p.setClipping(false);
    // Legend, top left inside the frame.
    QFontMetrics fm(font());
    double y = frame.top() + 6;
    for (int c = 0; c < names_.size(); ++c) {
        const QColor colour = kCurveColours[static_cast<std::size_t>(c) % std::size(kCurveColours)];
        p.setPen(QPen(colour, 2.0));
        p.drawLine(QPointF(frame.left() + 8, y + fm.height() / 2.0),
                   QPointF(frame.left() + 26, y + fm.height() / 2.0));
        p.setPen(palette().color(QPalette::Text));
        p.drawText(QPointF(frame.left() + 32, y + fm.ascent()), names_[c]);
        y += fm.height() + 2;
    }
}

}  // namespace sailtank
