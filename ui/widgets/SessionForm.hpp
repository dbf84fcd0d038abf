#pragma once
// The session's sections as editable panels, one tab per section (hull, mass, appendages, sails,
// wind, autopilot, procedure, numerics, view), built from the session's canonical JSON document
// so that every field of docs/session-format.md appears with its unit (from the key's suffix:
// length_m -> "length [m]"). The form only edits the document; whether it is a valid session is
// decided by the one session reader (app/SessionJson), and its error is shown on the field.
#include <QLabel>
#include <QString>
#include <QTabWidget>

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

class QLineEdit;
class QFormLayout;
class QMenu;

namespace sailtank {

class SessionForm : public QTabWidget {
    Q_OBJECT
public:
    explicit SessionForm(QWidget* parent = nullptr);

    void setDocument(const nlohmann::ordered_json& document);  // rebuilds the panels
    const nlohmann::ordered_json& document() const { return document_; }
    // Sets one value from elsewhere (the live controls); the field's text follows.
    void setValue(const std::string& pointer, const nlohmann::ordered_json& value);
    // Marks the field at `pointer` (a JSON pointer) as wrong; an empty pointer clears the mark.
    void showError(const std::string& pointer, const QString& message);
    QLineEdit* editor(const std::string& pointer) const;
    void showTab(const QString& section);  // the tab of a top-level section, by its key

    // The optional sections the user may add and remove ("/autopilot", "/appendages/keel"...),
    // offered in the tab bar's Sections menu, and a document in canonical key order holding each
    // at its defaults. An added section is a copy of its part of `reference` without its own
    // optional sub-sections, put where the canonical order has it; the reader then judges it as
    // any other edit.
    void setOptionalSections(const nlohmann::ordered_json& reference,
                             std::vector<std::string> pointers);
    bool hasSection(const std::string& pointer) const;
    void addSection(const std::string& pointer);     // emits edited; nothing if present
    void removeSection(const std::string& pointer);  // emits edited; nothing if absent

    // "length_m" -> "length [m]", "true_wind_angle_deg" -> "true wind angle [deg]".
    static QString fieldLabel(const std::string& key);

signals:
    void edited(const QString& pointer);  // the user changed the value at pointer

private:
    void addFields(QFormLayout* form, const nlohmann::ordered_json& node, const std::string& pointer);
    QWidget* fieldEditor(const nlohmann::ordered_json& value, const std::string& pointer);
    void commit(const std::string& pointer, const QString& text);
    nlohmann::ordered_json sectionDefaults(const std::string& pointer) const;
    void insertInCanonicalOrder(const nlohmann::ordered_json::json_pointer& pointer,
                                const nlohmann::ordered_json& value);
    void updateSectionsMenu();

    nlohmann::ordered_json document_;
    std::map<std::string, QLineEdit*> editors_;
    std::map<std::string, nlohmann::ordered_json::value_t> kinds_;
    std::string errorPointer_;
    QLabel* errorLabel_ = nullptr;
    nlohmann::ordered_json sectionReference_;
    std::vector<std::string> optionalSections_;
    QMenu* sectionsMenu_ = nullptr;
};

}  // namespace sailtank
