#include "ui/widgets/SessionForm.hpp"

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMenu>
#include <QScrollArea>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <charconv>

namespace sailtank {

namespace {

using Json = nlohmann::ordered_json;

// Key suffixes of the session format that are units, longest first.
constexpr std::array<std::pair<const char*, const char*>, 13> kUnitSuffixes{{
    {"_n_m_s_per_rad", "N m s/rad"},
    {"_n_s_per_m", "N s/m"},
    {"_deg_per_s", "deg/s"},
    {"_per_rad", "1/rad"},
    {"_kgm2", "kg m²"},
    {"_mps", "m/s"},
    {"_m2", "m²"},
    {"_kg", "kg"},
    {"_deg", "deg"},
    {"_knots", "kn"},
    {"_kn", "kn"},
    {"_m", "m"},
    {"_s", "s"},
}};

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

QString valueText(const Json& v) {
    if (v.is_string()) return QString::fromStdString(v.get<std::string>());
    if (v.is_number_integer()) return QString::number(v.get<long long>());
    if (v.is_number()) return QString::number(v.get<double>(), 'g', 15);
    if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
    if (v.is_null()) return {};
    return QString::fromStdString(v.dump());
}

// The text typed into a field as JSON of the kind the field had when the session was loaded
// (a number field stays a number field while "-" or "1e" is half typed).
Json parseValue(Json::value_t kind, const QString& text) {
    const std::string s = text.trimmed().toStdString();
    if (kind == Json::value_t::string) return s;
    if (kind == Json::value_t::boolean) {
        if (s == "true") return true;
        if (s == "false") return false;
        return s;  // the reader names what is expected
    }
    if (kind == Json::value_t::number_integer || kind == Json::value_t::number_unsigned ||
        kind == Json::value_t::number_float || kind == Json::value_t::null) {
        long long i = 0;
        auto [e1, c1] = std::from_chars(s.data(), s.data() + s.size(), i);
        if (c1 == std::errc() && e1 == s.data() + s.size()) return i;
        double d = 0.0;
        auto [e2, c2] = std::from_chars(s.data(), s.data() + s.size(), d);
        if (c2 == std::errc() && e2 == s.data() + s.size()) return d;
        return s;  // not a number: the reader reports it on this field
    }
    const Json parsed = Json::parse(s, nullptr, false);
    return parsed.is_discarded() ? Json(s) : parsed;
}

}  // namespace

SessionForm::SessionForm(QWidget* parent) : QTabWidget(parent) {
    setUsesScrollButtons(true);
    auto* sections = new QToolButton(this);
    sections->setObjectName("sectionsButton");
    sections->setText(tr("Sections"));
    sections->setToolTip(tr("Add or remove the session's optional sections"));
    sections->setPopupMode(QToolButton::InstantPopup);
    sectionsMenu_ = new QMenu(sections);
    sections->setMenu(sectionsMenu_);
    sections->setEnabled(false);
    setCornerWidget(sections, Qt::TopRightCorner);
}

void SessionForm::setOptionalSections(const Json& reference, std::vector<std::string> pointers) {
    sectionReference_ = reference;
    optionalSections_ = std::move(pointers);
    sectionsMenu_->clear();
    for (const std::string& pointer : optionalSections_) {
        if (!reference.contains(Json::json_pointer(pointer))) continue;
        QAction* action = sectionsMenu_->addAction(QString::fromStdString(pointer.substr(1)));
        action->setObjectName(QString::fromStdString("section:" + pointer));
        action->setCheckable(true);
        connect(action, &QAction::triggered, this, [this, pointer](bool checked) {
            if (checked)
                addSection(pointer);
            else
                removeSection(pointer);
        });
    }
    cornerWidget(Qt::TopRightCorner)->setEnabled(!sectionsMenu_->isEmpty());
    updateSectionsMenu();
}

bool SessionForm::hasSection(const std::string& pointer) const {
    return document_.contains(Json::json_pointer(pointer));
}

Json SessionForm::sectionDefaults(const std::string& pointer) const {
    Json value = sectionReference_.at(Json::json_pointer(pointer));
    for (const std::string& other : optionalSections_)
        if (other.rfind(pointer + "/", 0) == 0) {
            const Json::json_pointer child(other.substr(pointer.size()));
            if (value.contains(child)) value[child.parent_pointer()].erase(child.back());
        }
    return value;
}

void SessionForm::insertInCanonicalOrder(const Json::json_pointer& pointer, const Json& value) {
    const Json::json_pointer parent = pointer.parent_pointer();
    if (!document_.contains(parent)) insertInCanonicalOrder(parent, sectionDefaults(parent.to_string()));
    Json& target = document_[parent];
    const Json& order = sectionReference_.at(parent);
    const std::string key = pointer.back();
    // Keys in the reference's order, then any the reference does not know, as they were.
    Json rebuilt = Json::object();
    for (auto it = order.begin(); it != order.end(); ++it) {
        if (it.key() == key)
            rebuilt[key] = value;
        else if (target.contains(it.key()))
            rebuilt[it.key()] = target[it.key()];
    }
    for (auto it = target.begin(); it != target.end(); ++it)
        if (!rebuilt.contains(it.key())) rebuilt[it.key()] = *it;
    target = std::move(rebuilt);
}

void SessionForm::addSection(const std::string& pointer) {
    if (hasSection(pointer)) return;
    insertInCanonicalOrder(Json::json_pointer(pointer), sectionDefaults(pointer));
    setDocument(Json(document_));
    showTab(QString::fromStdString(pointer.substr(1, pointer.find('/', 1) - 1)));
    emit edited(QString::fromStdString(pointer));
}

void SessionForm::removeSection(const std::string& pointer) {
    if (!hasSection(pointer)) return;
    const Json::json_pointer p(pointer);
    document_[p.parent_pointer()].erase(p.back());
    setDocument(Json(document_));
    emit edited(QString::fromStdString(pointer));
}

void SessionForm::updateSectionsMenu() {
    for (QAction* action : sectionsMenu_->actions()) {
        const std::string pointer = action->objectName().toStdString().substr(8);  // "section:"
        action->setChecked(hasSection(pointer));
    }
}

QString SessionForm::fieldLabel(const std::string& key) {
    for (const auto& [suffix, unit] : kUnitSuffixes)
        if (endsWith(key, suffix)) {
            const std::string name = key.substr(0, key.size() - std::string(suffix).size());
            return QString::fromStdString(name).replace('_', ' ') + " [" + QString::fromUtf8(unit) +
                   "]";
        }
    return QString::fromStdString(key).replace('_', ' ');
}

void SessionForm::setDocument(const Json& document) {
    const int current = currentIndex();
    while (count() > 0) {
        QWidget* page = widget(0);
        removeTab(0);
        page->deleteLater();
    }
    editors_.clear();
    kinds_.clear();
    errorPointer_.clear();
    document_ = document;

    // Top-level plain fields (description) go to a first "general" tab; the run state
    // (restart) and the format version are not edited by hand.
    auto* general = new QWidget;
    auto* generalForm = new QFormLayout(general);
    errorLabel_ = new QLabel(general);
    errorLabel_->setStyleSheet("color: #b00020;");
    errorLabel_->setWordWrap(true);
    for (auto it = document_.begin(); it != document_.end(); ++it) {
        const std::string key = it.key();
        if (key == "format_version" || key == "restart") continue;
        const std::string pointer = "/" + key;
        if (it->is_object()) {
            auto* page = new QWidget;
            auto* form = new QFormLayout(page);
            addFields(form, *it, pointer);
            auto* scroll = new QScrollArea;
            scroll->setWidget(page);
            scroll->setWidgetResizable(true);
            addTab(scroll, QString::fromStdString(key));
        } else {
            generalForm->addRow(fieldLabel(key), fieldEditor(*it, pointer));
        }
    }
    generalForm->addRow(errorLabel_);
    insertTab(0, general, tr("general"));
    if (current >= 0 && current < count()) setCurrentIndex(current);
    updateSectionsMenu();
}

void SessionForm::addFields(QFormLayout* form, const Json& node, const std::string& pointer) {
    for (auto it = node.begin(); it != node.end(); ++it) {
        const std::string child = pointer + "/" + it.key();
        if (it->is_object()) {
            auto* box = new QGroupBox(QString::fromStdString(it.key()).replace('_', ' '));
            auto* inner = new QFormLayout(box);
            addFields(inner, *it, child);
            form->addRow(box);
        } else {
            form->addRow(fieldLabel(it.key()), fieldEditor(*it, child));
        }
    }
}

QWidget* SessionForm::fieldEditor(const Json& value, const std::string& pointer) {
    // A short array of numbers (a position, a colour range) gets one field per element.
    if (value.is_array() && !value.empty() && value.size() <= 3 &&
        std::all_of(value.begin(), value.end(), [](const Json& v) { return v.is_number(); })) {
        auto* row = new QWidget;
        auto* layout = new QHBoxLayout(row);
        layout->setContentsMargins(0, 0, 0, 0);
        for (std::size_t i = 0; i < value.size(); ++i)
            layout->addWidget(fieldEditor(value[i], pointer + "/" + std::to_string(i)));
        return row;
    }
    auto* edit = new QLineEdit(valueText(value));
    edit->setObjectName(QString::fromStdString(pointer));
    editors_[pointer] = edit;
    kinds_[pointer] = value.type();
    // Every keystroke is checked (validation as you type), the reader being the judge.
    connect(edit, &QLineEdit::textEdited, this,
            [this, pointer](const QString& text) { commit(pointer, text); });
    return edit;
}

void SessionForm::commit(const std::string& pointer, const QString& text) {
    const Json::json_pointer p(pointer);
    const auto kind = kinds_.find(pointer);
    document_[p] = parseValue(kind == kinds_.end() ? Json::value_t::null : kind->second, text);
    emit edited(QString::fromStdString(pointer));
}

void SessionForm::setValue(const std::string& pointer, const Json& value) {
    document_[Json::json_pointer(pointer)] = value;
    if (QLineEdit* edit = editor(pointer)) edit->setText(valueText(value));
}

void SessionForm::showTab(const QString& section) {
    for (int i = 0; i < count(); ++i)
        if (tabText(i) == section) setCurrentIndex(i);
}

QLineEdit* SessionForm::editor(const std::string& pointer) const {
    const auto it = editors_.find(pointer);
    return it == editors_.end() ? nullptr : it->second;
}

void SessionForm::showError(const std::string& pointer, const QString& message) {
    if (QLineEdit* old = editor(errorPointer_)) {
        old->setStyleSheet({});
        old->setToolTip({});
    }
    errorPointer_ = pointer;
    if (errorLabel_ != nullptr) errorLabel_->setText(message);
    // The reader may name an enclosing object (a missing field): mark the nearest editor below.
    QLineEdit* edit = editor(pointer);
    if (edit == nullptr && !pointer.empty())
        for (const auto& [p, e] : editors_)
            if (p.rfind(pointer + "/", 0) == 0) {
                edit = e;
                break;
            }
    if (edit != nullptr && !message.isEmpty()) {
        edit->setStyleSheet("background: #ffd8d8;");
        edit->setToolTip(message);
    }
}

}  // namespace sailtank
