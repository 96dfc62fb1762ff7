# ASCII-Stokoe: tab, dez and sig with diacritics, syllables and compounds; parse, validate, format,
# and the bridge to postures (README.md). The core is a static library (tests, benchmarks and
# fuzzers use it directly); sw_notation_stokoe wraps it as a NotationSystem plugin.
signwright_add_notation(stokoe DATA data/stokoe_symbols.json signwright::stokoe::detail symbolsJsonText)
