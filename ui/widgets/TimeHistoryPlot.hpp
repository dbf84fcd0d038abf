#pragma once
// Live 2-D plot of time histories (heel, yaw, rudder angle, speed...) drawn with QPainter, one
// curve per quantity, with export to PNG and CSV. Quantities carry their unit in their name.
#include <QStringList>
#include <QWidget>

#include <map>
#include <optional>
#include <vector>

namespace sailtank {

class TimeHistoryPlot : public QWidget {
    Q_OBJECT
public:
    explicit TimeHistoryPlot(QWidget* parent = nullptr);

    // One sample time with any of the quantities; a new name adds a curve.
    void addSample(double time_s, const std::vector<std::pair<QString, double>>& values);
    void clear();

    // A vertical line at a time (the step the history slider shows); nullopt: none.
    void setCursorTime(std::optional<double> time_s);
    std::optional<double> cursorTime() const { return cursor_; }

    QStringList quantities() const { return names_; }
    int sampleCount() const { return static_cast<int>(times_.size()); }

    // Throw std::runtime_error naming the file when it cannot be written.
    void exportPng(const QString& file);
    // Columns time_s then one per quantity; an empty cell where a quantity had no value yet.
    void exportCsv(const QString& file) const;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QStringList names_;
    std::vector<double> times_;
    std::vector<std::vector<double>> columns_;  // per quantity, NaN where absent
    std::optional<double> cursor_;
};

}  // namespace sailtank
