// output.cpp — JSON and text forms of a conversion (see output.h).
#include "cli/output.h"

#include <nlohmann/json.hpp>

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace gimbal {

namespace {

// One JSON object built in a fixed buffer and appended once: a conversion is
// 29 numbers of at most 24 characters each plus about 160 of keys, and
// appending piece by piece to a std::string measured slower.
class JsonLineWriter {
public:
    void text(std::string_view piece) {
        assert(static_cast<std::size_t>(end() - cursor_) >= piece.size());
        std::memcpy(cursor_, piece.data(), piece.size());
        cursor_ += piece.size();
    }

    void number(double value) {
        // Adding +0.0 turns −0 into 0: "-0" is correct but only confuses.
        const auto written = std::to_chars(cursor_, end(), value + 0.0);
        assert(written.ec == std::errc());
        cursor_ = written.ptr;
    }

    void numbers(const double* values, int count) {
        text("[");
        for (int n = 0; n < count; ++n) {
            if (n > 0) text(",");
            number(values[n]);
        }
        text("]");
    }

    void numbers(const glm::dvec3& values) {
        const double components[3] = {values.x, values.y, values.z};
        numbers(components, 3);
    }

    void numbers(const Quat& q) {
        const double wxyz[4] = {q.w, q.x, q.y, q.z};
        numbers(wxyz, 4);
    }

    void rows(const glm::dmat3& m) {
        text("[");
        for (int r = 0; r < 3; ++r) {
            if (r > 0) text(",");
            // GLM indexes [column][row].
            const double row[3] = {m[0][r], m[1][r], m[2][r]};
            numbers(row, 3);
        }
        text("]");
    }

    void boolean(bool value) { text(value ? "true" : "false"); }

    void appendTo(std::string& out) const { out.append(buffer_, static_cast<std::size_t>(cursor_ - buffer_)); }

private:
    char* end() { return buffer_ + sizeof buffer_; }

    char buffer_[2048];
    char* cursor_ = buffer_;
};

std::string formatText(double value) {
    if (std::abs(value) < kTextZeroBelow) value = 0.0;
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value + 0.0);
    return buffer;
}

std::string formatTuple(const glm::dvec3& values, const char* unit) {
    return "(" + formatText(values.x) + unit + ", " + formatText(values.y) + unit + ", " + formatText(values.z) + unit +
           ")";
}

std::string formatQuat(const Quat& q) {
    return "(" + formatText(q.w) + ", " + formatText(q.x) + ", " + formatText(q.y) + ", " + formatText(q.z) + ")";
}

std::string formatDeg(double angleRad) { return formatText(radToDeg(angleRad)) + "°"; }

// The first kLabelColumns columns of a text line: the label, then spaces.
constexpr std::size_t kLabelColumns = 25;

std::string label(std::string_view name) {
    std::size_t columns = 0;  // UTF-8 letters, not bytes: "R·v" is three
    for (const char byte : name)
        if ((static_cast<unsigned char>(byte) & 0xC0) != 0x80) ++columns;
    return std::string(name) + std::string(columns < kLabelColumns ? kLabelColumns - columns : 1, ' ');
}

// Three lines, the first after the label, the others under it.
void appendMatrixText(std::string_view name, const glm::dmat3& m, std::string& text) {
    for (int r = 0; r < 3; ++r) {
        text += label(r == 0 ? name : "") + "[";
        for (int c = 0; c < 3; ++c) {
            char cell[40];
            std::snprintf(cell, sizeof cell, " %10s", formatText(m[c][r]).c_str());
            text += cell;
        }
        text += " ]\n";
    }
}

// "R = Rx(a1)·Ry(a2)·Rz(a3)" for intrinsic XYZ, "R = Rz(a3)·Ry(a2)·Rx(a1)"
// for extrinsic xyz: the product the angles stand for.
std::string productFormula(const EulerSeq& seq) {
    std::string formula = "R = ";
    for (int n = 0; n < 3; ++n) {
        const int term = seq.isIntrinsic() ? n : 2 - n;
        if (n > 0) formula += "·";
        formula += 'R';
        formula += static_cast<char>(axisLetter(seq.axis(term)) - 'A' + 'a');
        formula += "(a" + std::to_string(term + 1) + ")";
    }
    return formula;
}

// ,"tools":[...]: each form as {"tool", "label", "axes", "form" ("euler" or
// "quat"), "order" (where the tool takes one), "names", "values", "unit",
// "gimbal_lock", "code"}, keys in that order. Strings, so through nlohmann,
// which escapes them and writes numbers that read back exactly.
void appendToolsJson(const std::vector<ToolForm>& forms, std::string& out) {
    nlohmann::ordered_json tools = nlohmann::ordered_json::array();
    for (const ToolForm& form : forms) {
        const ToolConvention& convention = toolConvention(form.tool);
        nlohmann::ordered_json entry;
        entry["tool"] = kToolNames.nameOf(form.tool);
        entry["label"] = convention.label;
        entry["axes"] = convention.axes;
        entry["form"] = form.quaternion ? "quat" : "euler";
        if (!form.variant.empty()) entry["order"] = form.variant;
        nlohmann::ordered_json names = nlohmann::ordered_json::array();
        nlohmann::ordered_json values = nlohmann::ordered_json::array();
        for (const ToolValue& value : form.values) {
            names.push_back(value.name);
            values.push_back(value.value + 0.0);  // −0 as 0, as the other numbers
        }
        entry["names"] = names;
        entry["values"] = values;
        entry["unit"] = kToolUnitNames.nameOf(form.values.front().unit);
        entry["gimbal_lock"] = form.gimbalLock;
        entry["code"] = form.code;
        tools.push_back(entry);
    }
    out += ",\"tools\":" + tools.dump();
}

// One line per form: the tool, its numbers by name and unit, how it is given
// them; the first form of a tool is followed by the tool's axes.
void appendToolsText(const std::vector<ToolForm>& forms, std::string& text) {
    text += "as other tools write it (each in its own axes; docs/conventions.md)\n";
    for (std::size_t n = 0; n < forms.size(); ++n) {
        const ToolForm& form = forms[n];
        const ToolConvention& convention = toolConvention(form.tool);
        std::string names, values;
        for (const ToolValue& value : form.values) {
            names += (names.empty() ? "" : ", ") + std::string(value.name);
            values += (values.empty() ? "" : ", ") + formatText(value.value) + (value.unit == ToolUnit::Deg ? "°" : "");
        }
        const char* unit = form.values.front().unit == ToolUnit::Rad ? " rad" : "";
        text += label(std::string(convention.label) + (form.variant.empty() ? "" : " " + form.variant)) + "(" + names +
                ") = (" + values + ")" + unit + (form.gimbalLock ? ", gimbal lock" : "") + "   " + form.code + "\n";
        if (n + 1 == forms.size() || forms[n + 1].tool != form.tool)
            text += label("") + "axes: " + convention.axes + "\n";
    }
}

}  // namespace

void appendConversionJson(const Conversion& conversion, std::string& out) {
    JsonLineWriter json;
    json.text("{\"quat\":");
    json.numbers(conversion.quat);
    json.text(",\"matrix\":");
    json.rows(conversion.matrix);
    json.text(",\"axis_angle\":{\"axis\":");
    json.numbers(conversion.axisAngle.axis);
    json.text(",\"deg\":");
    json.number(radToDeg(conversion.axisAngle.angleRad));
    json.text("},\"rotvec\":");
    json.numbers(conversion.rotationVectorRad);
    json.text(",\"euler\":{\"seq\":\"");
    json.text(conversion.seq.name());
    json.text("\",\"deg\":");
    const glm::dvec3& angles = conversion.euler.anglesRad;
    json.numbers(glm::dvec3(radToDeg(angles.x), radToDeg(angles.y), radToDeg(angles.z)));
    json.text(",\"gimbal_lock\":");
    json.text(conversion.euler.gimbalLock ? "true}" : "false}");
    json.appendTo(out);
    if (!conversion.tools.empty()) appendToolsJson(conversion.tools, out);
    out += '}';
}

void appendErrorJson(std::string_view message, std::string& out) {
    nlohmann::json error;
    error["error"] = std::string(message);
    out += error.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string formatConversionText(const Conversion& conversion) {
    const glm::dvec3 eulerDeg(radToDeg(conversion.euler.anglesRad.x), radToDeg(conversion.euler.anglesRad.y),
                              radToDeg(conversion.euler.anglesRad.z));
    std::string text;
    text += "quaternion (w, x, y, z)  " + formatQuat(conversion.quat) + "\n";
    appendMatrixText("matrix (rows)", conversion.matrix, text);
    text += "axis-angle               axis " + formatTuple(conversion.axisAngle.axis, "") + ", angle " +
            formatText(radToDeg(conversion.axisAngle.angleRad)) + "°\n";
    text += "rotation vector (rad)    " + formatTuple(conversion.rotationVectorRad, "") + "\n";
    text += "euler " + conversion.seq.name() + " (deg)          " + formatTuple(eulerDeg, "°") + "   " +
            (conversion.seq.isIntrinsic() ? "intrinsic: " : "extrinsic: ") + productFormula(conversion.seq) + "\n";
    if (conversion.euler.gimbalLock) {
        text += "gimbal lock              yes: a2 = " + formatText(eulerDeg.y) +
                "° puts the axes of a1 and a3 in line, so only their combined\n"
                "                         turn is determined; a3 is set to 0 and a1 carries all of it\n";
    } else {
        text += "gimbal lock              no\n";
    }
    if (!conversion.tools.empty()) appendToolsText(conversion.tools, text);
    return text;
}

void appendCompositionJson(const Composition& composition, std::string& out) {
    JsonLineWriter head;
    head.text("{\"a\":{\"quat\":");
    head.numbers(composition.a);
    head.text("},\"b\":{\"quat\":");
    head.numbers(composition.b);
    head.text("},\"a_then_b\":");
    head.appendTo(out);
    appendConversionJson(composition.aThenB, out);
    out += ",\"b_then_a\":";
    appendConversionJson(composition.bThenA, out);
    JsonLineWriter tail;
    tail.text(",\"angle_between_deg\":");
    tail.number(radToDeg(composition.angleBetweenRad));
    tail.text("}");
    tail.appendTo(out);
}

void appendApplicationJson(const Application& application, std::string& out) {
    JsonLineWriter json;
    json.text("{\"quat\":");
    json.numbers(application.quat);
    json.text(",\"matrix\":");
    json.rows(application.matrix);
    json.text(",\"vector\":");
    json.numbers(application.vector);
    json.text(",\"matrix_times_vector\":");
    json.numbers(application.byMatrix);
    json.text(",\"sandwich\":");
    json.numbers(application.sandwich);
    json.text(",\"largest_difference\":");
    json.number(application.largestDifference);
    json.text("}");
    json.appendTo(out);
}

void appendInterpolationJson(const Interpolation& interpolation, std::string& out) {
    const Interpolation& i = interpolation;
    JsonLineWriter json;
    json.text("{\"a\":{\"quat\":");
    json.numbers(i.a);
    json.text("},\"b\":{\"quat\":");
    json.numbers(i.b);
    json.text("},\"t\":");
    json.number(i.t);
    json.text(",\"dot\":");
    json.number(i.dot);
    json.text(",\"shortest\":");
    json.boolean(i.shortest);
    json.text(",\"negated\":");
    json.boolean(i.negated);
    json.text(",\"target\":");
    json.numbers(i.target);
    json.text(",\"arc_deg\":{\"shorter\":");
    json.number(radToDeg(i.shorterArcRad));
    json.text(",\"longer\":");
    json.number(radToDeg(i.longerArcRad));
    json.text(",\"path\":");
    json.number(radToDeg(i.pathArcRad));
    json.text("},\"lerp\":{\"quat\":");
    json.numbers(i.lerp);
    json.text(",\"norm\":");
    json.number(i.lerpNorm);
    json.text("},\"nlerp\":{\"quat\":");
    json.numbers(i.nlerp.quat);
    json.text(",\"turned_deg\":");
    json.number(radToDeg(i.nlerp.turnedRad));
    json.text("},\"slerp\":{\"quat\":");
    json.numbers(i.slerp.quat);
    json.text(",\"turned_deg\":");
    json.number(radToDeg(i.slerp.turnedRad));
    json.text("}}");
    json.appendTo(out);
}

std::string formatCompositionText(const Composition& composition) {
    std::string text;
    text += label("A (before then)") + "quaternion " + formatQuat(composition.a) + "\n";
    text += label("B (after then)") + "quaternion " + formatQuat(composition.b) + "\n";
    text += "\nA then B = qB·qA\n" + formatConversionText(composition.aThenB);
    text += "\nB then A = qA·qB\n" + formatConversionText(composition.bThenA);
    text += "\n" + label("the two orders") + formatDeg(composition.angleBetweenRad) + " apart: ";
    // Zero as printed: the products are equal up to round-off.
    text += composition.angleBetweenRad < kTextZeroBelow ? "the same rotation; these two commute\n"
                                                         : "the order matters, rotations do not commute\n";
    return text;
}

std::string formatApplicationText(const Application& application) {
    const Quat& p = application.sandwich;
    std::string text;
    text += label("rotation") + "quaternion " + formatQuat(application.quat) + "\n";
    appendMatrixText("R (rows)", application.matrix, text);
    text += label("v") + formatTuple(application.vector, "") + "\n";
    text += label("R·v") + formatTuple(application.byMatrix, "") + "\n";
    text += label("q·(0, v)·q⁻¹") + formatQuat(p) + "   w = 0, (x, y, z) = v rotated\n";
    char difference[32];
    std::snprintf(difference, sizeof difference, "%.2g", application.largestDifference);
    text += label("they agree") +
            (application.largestDifference == 0.0
                 ? std::string("exactly")
                 : "within " + std::string(difference) + " (round-off), component by component") +
            "\n";
    return text;
}

std::string formatInterpolationText(const Interpolation& interpolation) {
    const Interpolation& i = interpolation;
    std::string text;
    text += label("A") + "quaternion " + formatQuat(i.a) + "\n";
    text += label("B") + "quaternion " + formatQuat(i.b) + "\n";
    text += label("dot(qA, qB)") + formatText(i.dot);
    if (i.negated) {
        text += " < 0: qB is negated to take the shorter arc (−qB is the same rotation)\n";
    } else if (i.dot < 0.0) {
        text += " < 0: qB is kept as given (--no-shortest), so the path takes the longer arc\n";
    } else {
        text += " ≥ 0: qB is already at the end of the shorter arc; nothing is negated";
        text += i.shortest ? "\n" : " (--no-shortest changes nothing)\n";
    }
    text += label("arcs from A to B") + "shorter " + formatDeg(i.shorterArcRad) + ", longer " +
            formatDeg(i.longerArcRad) + ": this path turns " + formatDeg(i.pathArcRad) + "\n";
    text += label("t") + formatText(i.t) + "\n";
    const char* target = i.negated ? "(−qB)" : "qB";
    text += label("LERP") + formatQuat(i.lerp) + "   norm " + formatText(i.lerpNorm) + ": (1 − t)·qA + t·" + target +
            ", not normalised\n";
    text += label("NLERP") + formatQuat(i.nlerp.quat) + "   turned " + formatDeg(i.nlerp.turnedRad) + " of " +
            formatDeg(i.pathArcRad) + "\n";
    text += label("SLERP") + formatQuat(i.slerp.quat) + "   turned " + formatDeg(i.slerp.turnedRad) + " of " +
            formatDeg(i.pathArcRad) + "\n";
    return text;
}

namespace {

Result<Conversion> compute(const ConversionRequest& request) { return convert(request); }
Result<Composition> compute(const ComposeRequest& request) { return composeRotations(request); }
Result<Application> compute(const ApplyRequest& request) { return applyRotation(request); }
Result<Interpolation> compute(const InterpRequest& request) { return interpolateRotations(request); }

void appendJson(const Conversion& answer, std::string& out) { appendConversionJson(answer, out); }
void appendJson(const Composition& answer, std::string& out) { appendCompositionJson(answer, out); }
void appendJson(const Application& answer, std::string& out) { appendApplicationJson(answer, out); }
void appendJson(const Interpolation& answer, std::string& out) { appendInterpolationJson(answer, out); }

std::string textOf(const Conversion& answer) { return formatConversionText(answer); }
std::string textOf(const Composition& answer) { return formatCompositionText(answer); }
std::string textOf(const Application& answer) { return formatApplicationText(answer); }
std::string textOf(const Interpolation& answer) { return formatInterpolationText(answer); }

}  // namespace

Result<bool> appendAnswer(const Request& request, AnswerForm form, std::string& out) {
    return std::visit(
        [form, &out](const auto& asked) {
            const auto answer = compute(asked);
            if (!answer) return Result<bool>::failure(answer.error());
            if (form == AnswerForm::Json) {
                appendJson(answer.value(), out);
            } else {
                out += textOf(answer.value());
            }
            return Result<bool>::success(true);
        },
        request);
}

}  // namespace gimbal
