// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PreIntegrationKernel.h
 * @brief Pre-integrated classification (Engel, Kraus and Ertl, 2001): the colour and opacity
 * of a slab between two slices whose front and back samples are s_f and s_b, with the scalar
 * varying linearly across it, so that thin features crossing the slices obliquely no longer
 * show as bands.
 *
 * The opacity per unit distance alpha(s) has the extinction tau(s) = -ln(1 - alpha(s)); a slab
 * of @p exponent unit distances has the optical depth exponent * mean(tau over [s_f, s_b]) and
 * the opacity 1 - exp(-depth); its colour is the extinction-weighted mean colour (Engel's
 * table without self-attenuation). For s_f == s_b this is 1 - (1 - alpha(s))^exponent, the
 * per-slice classification exactly. Means come from prefix sums over the table's entries.
 */
#ifndef PreIntegrationKernel_h
#define PreIntegrationKernel_h

#include "CurviFlowKernelsModule.h" // for export macro

#include <vector>

namespace curviflow
{

/**
 * The size x size RGBA table (row b = back sample, column f = front sample; entry
 * 4 (b size + f)) from @p rgb (3 per entry) and @p alpha (opacity per unit distance, one per
 * entry) for slabs of @p exponent unit distances. Colours are not premultiplied.
 */
CURVIFLOWKERNELS_EXPORT std::vector<float> PreIntegratedTable(
  const std::vector<float>& rgb, const std::vector<float>& alpha, double exponent);

} // namespace curviflow

#endif
