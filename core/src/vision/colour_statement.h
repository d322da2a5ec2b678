// One colour statement, "colour <id 1..10> mean <r> <g> <b> covariance <rr> <rg> <rb> <gg> <gb>
// <bb>", as the colour-model file and the calibration profile's inline model both write it.
#pragma once

#include "chromocap/colour_model.h"
#include "text/statement_reader.h"

#include <array>
#include <string>

namespace chromocap::colour_text {

// Reads the statement at `r` (keyword "colour") into model.colours[id - 1]; refuses an id seen
// before. Returns "" or the error naming the line and field.
std::string readColour(text::StatementReader& r, ColourModel& model, std::array<bool, kColourCount>& seen);

// "<source>: field 'colour': id <n> is missing" for the first id not seen, else "".
std::string missingColour(std::string_view source, const std::array<bool, kColourCount>& seen);

}  // namespace chromocap::colour_text
