// Tool paths as CAM systems write them, read into the points `surfcap path` follows:
// - G-code (RS-274 / ISO 6983; .nc .ngc .gcode .tap): G0 (rapid: a link, not machined), G1, G2/G3
//   (arcs by I J K, incremental from the start, or by R, negative for the long way round; helical
//   where the third axis moves), F (units per minute, G94), G17/G18/G19 (arc plane), G20/G21 (inch,
//   mm), G90/G91 (absolute, incremental), G40/G49/G80/G94 and G54 (accepted: nothing to do), N
//   numbers, ( ) and ; comments, % lines, M and S and T words (spindle, coolant, tool: not motion).
//   Anything else (cutter compensation G41/G42, tool length G43, other work offsets, canned cycles,
//   rotary axes A B C, subprograms and macros) is refused with its line: it would move the tool
//   somewhere else than the file's coordinates say.
// - APT CL data (.cls .apt): GOTO/x,y,z[,i,j,k], RAPID (the next GOTO is a link), FEDRAT/f (per
//   minute), UNITS/MM|INCHES, $$ comments, $ continuations; non-motion records (PARTNO, MACHIN, CUTTER,
//   TLAXIS, SPINDL, COOLNT, LOADTL, MULTAX, PPRINT, INTOL, OUTTOL, FINI, END ...) are skipped, other
//   motion records (CIRCLE, GOFWD ...) refused with their line.
// Both in the file's own unit (mm unless it says inches), converted to mm here.
#pragma once

#include <string>

#include "pipeline/io/path_csv.h"

namespace surfcap {

/// Whether `file` is G-code or APT CL data by its extension.
bool IsGcodeFile(const std::string& file);
bool IsAptFile(const std::string& file);

/// The path of a G-code file: each cutting move's end, arcs sampled every `arc_step_mm` along them
/// (at least 4 points a turn) and finer where a piece's chord would stray more than
/// `chord_tolerance_mm` from the arc (0: no such bound), the start of a cut after a rapid move with
/// gap_before; points in mm. Throws SurfcapError(kExitBadInput) "FILE: line N: ..." on what it does
/// not support or cannot read.
PathCsv ParseGcode(const std::string& file, const std::string& text, double arc_step_mm,
                   double chord_tolerance_mm = 0);

/// The path of an APT CL file (GOTO points; those after RAPID are links), in mm.
PathCsv ParseAptCl(const std::string& file, const std::string& text);

}  // namespace surfcap
