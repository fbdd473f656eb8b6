# transfer_add_script(NAME SCRIPT TIMEOUT): test transfer.NAME runs the Python
# check SCRIPT of this folder (label transfer, under ./Alltest)
function(transfer_add_script name script timeout)
    add_test(NAME transfer.${name}
        COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/${script})
    set_tests_properties(transfer.${name} PROPERTIES
        LABELS transfer TIMEOUT ${timeout})
endfunction()

# bin/demCollapse.py against hand computations (no DEM run, about 1 s)
transfer_add_script(demCollapseOutputs testDemCollapse.py 60)
# bin/transferComparison --short: a = 0.5 at half size, DEM and continuum,
# with a second DEM realisation (--dem-seeds 2: checkTransfer's check 8)
add_test(NAME transfer.collapseShort
    COMMAND ${CMAKE_CURRENT_LIST_DIR}/runTransfer
            ${CMAKE_CURRENT_BINARY_DIR}/short --short -- --dem-seeds 2)
set_tests_properties(transfer.collapseShort PROPERTIES
    LABELS transfer TIMEOUT 1200 PROCESSORS 2)
# the full comparison, bin/transferComparison's default (a = 0.5 and 2 on
# 2.5 mm cells with the bed's slip measured in DEM chutes, tutorials/bedSlip;
# the 14 mm silo with the dilatant granular phase; the appendix and the
# calibrated coefficients) with five DEM realisations per case and issue
# 14's acceptance (10 %) against the realisations' mean, asserted on the
# calibrated dictionary of ./Allrun (run ./Allrun first; the appendix's
# REPORTED)
add_test(NAME transfer.collapse
    COMMAND ${CMAKE_CURRENT_LIST_DIR}/runTransfer
            ${CMAKE_CURRENT_BINARY_DIR}/full --acceptance --
            --dem-seeds 2,3,4,5)
set_tests_properties(transfer.collapse PROPERTIES
    LABELS "transfer;long" TIMEOUT 5400 PROCESSORS 2)
# the comparison as it was until 2026-12-23 (5 mm cells, the no-slip bed),
# the acceptance REPORTED: on these cells without the slip the calibrated
# law misses the a = 2 final height (README, "Status of the acceptance")
add_test(NAME transfer.collapseNoSlip
    COMMAND ${CMAKE_CURRENT_LIST_DIR}/runTransfer
            ${CMAKE_CURRENT_BINARY_DIR}/noSlip --report-acceptance --
            --silo none --cell-size 5e-3 --bed-slip-length 0
            --dem-seeds 2,3,4,5)
set_tests_properties(transfer.collapseNoSlip PROPERTIES
    LABELS "transfer;long" TIMEOUT 3600 PROCESSORS 2)
# The cohesive (wet) collapse at a = 0.5 (bin/transferComparison --sigma):
# the DEM with the calibration's liquid bridges at sigma = 0.04 and 0.15 N/m
# (Bo_g about 0.2 and 0.8), the continuum with the same sigma, contact angle
# and coefficient dictionaries; checkTransfer.py checks the outputs (columns,
# the same mass, the recomputed relative differences and Bo_g, the bridges
# formed, bond.csv) and REPORTS the agreement (issue 14: "report the cohesive
# cases"). 1143 s measured on the loaded 2-core machine (README), on 5 mm
# cells and the no-slip bed (the default with --sigma: tutorials/bedSlip is
# the dry grains')
add_test(NAME transfer.collapseWet
    COMMAND ${CMAKE_CURRENT_LIST_DIR}/runTransfer
            ${CMAKE_CURRENT_BINARY_DIR}/wet --acceptance --
            --cases 0.5 --sigma 0.04,0.15 --silo none --cell-size 5e-3)
set_tests_properties(transfer.collapseWet PROPERTIES
    LABELS "transfer;long" TIMEOUT 3600 PROCESSORS 2)
# The tall column, a = 6 (demCore/cases/collapseA6.toml, L0 = 20 mm, H0 =
# 120 mm, slab 0.6 m; continuum on 2.5 mm cells, 8 across the column): DEM
# and continuum with checkTransfer's checks 1-6; issue 14's acceptance is
# REPORTED (its cases are a = 0.5 and 2), not asserted; the no-slip bed of
# its figures in README
add_test(NAME transfer.collapseA6
    COMMAND ${CMAKE_CURRENT_LIST_DIR}/runTransfer
            ${CMAKE_CURRENT_BINARY_DIR}/collapseA6 --report-acceptance --
            --cases 6 --silo none --bed-slip-length 0)
set_tests_properties(transfer.collapseA6 PROPERTIES
    LABELS "transfer;long" TIMEOUT 5400 PROCESSORS 2)
# bin/transferComparison's set-up of the continuum from a DEM column (no
# run, about 1 s): the default cell per case, the a = 6 case's mesh, column
# and mass, mixed --cases lists
transfer_add_script(collapseSetup testTransferSetup.py 60)
# bin/demCollapseRheology.py (the collapse DEM's local mu(I, pg*) by a
# Cartesian coarse-graining) on synthetic snapshots by hand (about 2 s)
transfer_add_script(collapseRheology testCollapseRheology.py 60)
# bin/collapseBedSlip.py (the continuum collapse's bed slip) by hand (0.2 s)
transfer_add_script(collapseBedSlip testCollapseBedSlip.py 60)
# a short DEM chute (chute.toml at 11 deg for 3 s, bin/demChute.py run):
# the weight, the momentum balance and a flowing bulk (about 1 min alone)
add_test(NAME transfer.chuteShort
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/testChuteShort.py
            ${CMAKE_CURRENT_BINARY_DIR}/chuteShort)
set_tests_properties(transfer.chuteShort PROPERTIES LABELS transfer TIMEOUT 900)
# bin/demChute.py (the chute's layer coarse-graining, the fit of mu_inf and
# I_o) against hand computations on a synthetic sheared lattice and on
# synthetic chutes that follow a known branch (about 3 s)
transfer_add_script(chuteRheology testDemChute.py 60)
# bin/siloDischarge.py (the silo's discharge rate and Beverloo fit, shared by
# the DEM and the continuum) against hand computations (about 1 s)
transfer_add_script(siloDischarge testSiloDischarge.py 60)
# bin/demSilo.py (the DEM silo's discharge.csv and summary.csv) against hand
# computations on a synthetic run (about 1 s)
transfer_add_script(demSiloOutputs testDemSilo.py 60)
# bin/fitDilatancy.py (phi_eq(I) of the dilatant phase from the CG of the dry
# split-bottom runs) on synthetic runs with a known law (about 1 s)
transfer_add_script(fitDilatancy testFitDilatancy.py 120)
# bin/transferErrorBand (the collapse's prediction band from the calibration's
# bootstrap covariance): J C J^T, the +1 sigma dictionary and fit.h5 reading
# against hand computations (about 1 s)
transfer_add_script(errorBand testErrorBand.py 120)
# The slot silo alone at three outlet widths (11, 14, 20 mm), DEM and continuum
# (bin/transferSilo.py; the continuum's dilatant granular phase, the
# default), with issue 14's acceptance: the continuum's rate within 15 % of
# the DEM's (README, "The dilatant granular phase")
add_test(NAME transfer.silo
    COMMAND ${CMAKE_CURRENT_LIST_DIR}/runTransfer
            ${CMAKE_CURRENT_BINARY_DIR}/silo --acceptance --
            --cases none --silo 0.011,0.014,0.02)
set_tests_properties(transfer.silo PROPERTIES
    LABELS "transfer;long" TIMEOUT 3600 PROCESSORS 2)
# The same with the incompressible granular phase (--silo-dilatancy off), the
# acceptance REPORTED: it discharges 1.5-1.8 times the DEM's rate (README)
add_test(NAME transfer.siloIncompressible
    COMMAND ${CMAKE_CURRENT_LIST_DIR}/runTransfer
            ${CMAKE_CURRENT_BINARY_DIR}/siloIncompressible --report-acceptance --
            --cases none --silo 0.011,0.014,0.02 --silo-dilatancy off)
set_tests_properties(transfer.siloIncompressible PROPERTIES
    LABELS "transfer;long" TIMEOUT 3600 PROCESSORS 2)
