# Bad input to `gap8sim plan` and `gap8sim infer`: each message and exit status (issue 10).
set(pgm_seeds ${CMAKE_SOURCE_DIR}/tests/fuzz/seeds/pgm_reader)

# gap8_cli_status(NAME STATUS REGEX ARGS...): `gap8sim ARGS...` exits with STATUS and prints REGEX
# (${gap8_expect}, expect_output.sh; gap8_cli_expect in CMakeLists.txt is the keyword form of the same check).
function(gap8_cli_status name status regex)
  add_test(NAME ${name} COMMAND ${gap8_expect} ${status} ${regex} $<TARGET_FILE:gap8sim> ${ARGN})
endfunction()

# An input that is a directory, a missing file, a bad or truncated header, a size other than 200x200.
gap8_cli_status(cli.infer_input_dir 2 "^gap8sim: .*/tests/cli: is a directory, not a binary PGM image \\(P5\\)"
                infer --input ${CMAKE_CURRENT_SOURCE_DIR})
gap8_cli_status(cli.infer_input_missing 2 "nope.pgm: cannot open: No such file or directory"
                infer --input ${CMAKE_CURRENT_BINARY_DIR}/nope.pgm)
gap8_cli_status(cli.infer_input_16bit 2 "sixteen_bit.pgm: PGM header, byte 7: maxval 65535: only 8-bit PGM with maxval 255"
                infer --input ${pgm_seeds}/sixteen_bit.pgm)
gap8_cli_status(cli.infer_input_binary 2 "gap8sim: PGM header, byte 0: expected the magic number \"P5\" \\(binary PGM\\), found \"\\\\x7fE\"$"
                infer --input $<TARGET_FILE:gap8sim>)
gap8_cli_status(cli.infer_input_truncated 2 "truncated_pixels.pgm: truncated PGM: 30 pixel bytes from byte 11, the header's 8x8 needs 64"
                infer --input ${pgm_seeds}/truncated_pixels.pgm)
gap8_cli_status(cli.infer_input_huge 2 "huge_declared.pgm: truncated PGM: 2 pixel bytes from byte 17, the header's 4096x4096 needs 16777216"
                infer --input ${pgm_seeds}/huge_declared.pgm)
gap8_cli_status(cli.infer_input_size 2 "comments.pgm: image is 4x3, the network takes 200x200 \\(use --crop"
                infer --input ${pgm_seeds}/comments.pgm)
gap8_cli_status(cli.infer_input_crop_small 2 "wide_for_crop.pgm: image 64x8 is smaller than the 200x200 crop"
                infer --crop --input ${pgm_seeds}/wide_for_crop.pgm)

# A weight blob that is a directory, and a missing one.
add_test(NAME cli.infer_weights_blob_dir
         COMMAND sh -c "d=$1/blobs_dir; rm -rf $d; mkdir -p $d/ConvBNRelu0_weights.hex; exec sh $2 2 \"$d/ConvBNRelu0_weights.hex: is a directory, not a DORY weight blob \\\\(the blob of layer first_conv \\\\(ConvBNRelu0\\\\), 1312 bytes\\\\)\" $3 infer --weights $d"
                 sh ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.sh $<TARGET_FILE:gap8sim>)
gap8_cli_status(cli.infer_weights_missing 2 "nowhere/ConvBNRelu0_weights.hex: cannot open: No such file or directory \\(the blob of layer first_conv \\(ConvBNRelu0\\), 1312 bytes\\)"
                infer --weights ${CMAKE_CURRENT_BINARY_DIR}/nowhere)

# A value after a switch, a stray positional argument.
gap8_cli_status(cli.plan_switch_value 2 "gap8sim plan: --bypass takes no value, found 'yes' after it \\(write --bypass alone\\)"
                plan --bypass yes)
gap8_cli_status(cli.plan_switch_value_after_option 2 "gap8sim plan: --json takes no value, found 'true' after it"
                plan --gamma 0.5 --json true)
gap8_cli_status(cli.infer_switch_value 2 "gap8sim infer: --crop takes no value, found 'no' after it"
                infer --crop no)
gap8_cli_status(cli.plan_stray_argument 2 "gap8sim plan: unexpected argument 'resblock': this command takes no positional arguments"
                plan resblock)

# Numeric options: a range each, "-5", "nan", "1e12" and 0 named.
gap8_cli_status(cli.plan_gamma_negative 2 "gap8sim plan: --gamma: '-5' is not a number > 0 and <= 1" plan --gamma -5)
gap8_cli_status(cli.plan_gamma_nan 2 "gap8sim plan: --gamma: 'nan' is not a number > 0 and <= 1" plan --gamma nan)
gap8_cli_status(cli.plan_gamma_family 2 "gamma 0.3 is not one of 0.125, 0.25, 0.5, 1.0" plan --gamma 0.3)
gap8_cli_status(cli.plan_l1_budget_zero 2 "--l1-budget-bytes: '0' is not a whole number >= 1" plan --l1-budget-bytes 0)
gap8_cli_status(cli.plan_l1_budget_negative 2 "--l1-budget-bytes: '-5' is not a whole number >= 1" plan --l1-budget-bytes -5)
gap8_cli_status(cli.plan_l1_budget_real 2 "--l1-budget-bytes: '1e12' is not a whole number >= 1" plan --l1-budget-bytes 1e12)
gap8_cli_status(cli.plan_l1_budget_over_l1 2 "--l1-budget-bytes: 100000 is more than the L1 of the configuration \\(cluster.tcdm.size_bytes = 65536\\)"
                plan --l1-budget-bytes 100000)
gap8_cli_status(cli.plan_l1_budget_tiny 0 "^ 0 first_conv .* 574 DOES NOT FIT in L1$" plan --l1-budget-bytes 100)
gap8_cli_status(cli.infer_seed_negative 2 "gap8sim infer: --seed: '-5' is not a whole number >= 0" infer --seed -5)
gap8_cli_status(cli.infer_quantum_zero 2 "gap8sim infer: --quantum: '0' is not a number > 0" infer --quantum 0)
gap8_cli_status(cli.infer_quantum_nan 2 "gap8sim infer: --quantum: 'nan' is not a number > 0" infer --quantum nan)
gap8_cli_status(cli.infer_gamma_inf 2 "gap8sim infer: --gamma: 'inf' is not a number > 0 and <= 1" infer --gamma inf)

# An L2 smaller than the plan's peaks is flagged like an L1 overflow (and, like it, exits 0: a report).
gap8_cli_status(cli.plan_l2_overflow 0
                "L2 peak, DORY prefetch \\(modelled\\): 409728 B  \\(during layer 1 pool. .*\\)  DOES NOT FIT in L2 \\(262144 B\\): 147584 B over"
                plan -p memory.l2.size_bytes=0x40000)
gap8_cli_status(cli.plan_l2_overflow_layer 0 "^ 1 pool .* DOES NOT FIT in L2 \\(262144 B\\): 400000 B dynamic, 409728 B DORY$"
                plan -p memory.l2.size_bytes=0x40000)
gap8_cli_status(cli.plan_l2_overflow_json 0 "\"l2_fits_dory_prefetch\": false"
                plan -p memory.l2.size_bytes=0x40000 --json)
gap8_cli_status(cli.plan_l2_fits 0 "\"l2_fits_dory_prefetch\": true" plan --json)
gap8_cli_status(cli.plan_all_l2_overflow 0 "resblock-g1.0-bypass: DOES NOT FIT in L2 \\(262144 B\\)"
                plan --all -p memory.l2.size_bytes=0x40000)
