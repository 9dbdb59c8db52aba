#!/usr/bin/env bash
# The acceptance report in Simplified Chinese: `rinscal --batch
# --language zh_CN` on the 10-minute session of test_report.sh. The PDF holds
# the Chinese headings, captions, verdicts and sign-off with the parameter
# names and units as they are, and embeds Noto Sans CJK SC; the command line
# stays English; an unknown language is bad usage. Page 1 and the parameter
# page go to PNG under the screenshot folder for a person to look at.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rinscal=$1
work=$2
shots=$3
rm -rf "$work" && mkdir -p "$work" "$shots" && cd "$work"
# shellcheck source=common.sh
source "$here/common.sh"

cp "$here/short_path.json" short.json
sim=(--batch --simulate --path short.json --rate 100 --duration 600 --seed 7)
# The shipped limits reject a 10-minute session: both verdicts show.
expect_exit 1 "$rinscal" "${sim[@]}" --unit RINS-0042 --operator 张工 --report zh.pdf --language zh_CN
grep -q "^acceptance: REJECTED against " out.txt || fail "command line not English: $(cat out.txt)"
grep -q "^report written to zh.pdf" out.txt || fail "no English report line: $(cat out.txt)"

# Qt writes the ToUnicode map of a glyph that Noto Sans CJK shares between a
# Kangxi radical and the ideograph with the radical (U+2F00-2FD5 before
# U+4E00): copied text reads "⽇期" for "日期". NFKC maps the radicals back.
pdftotext -layout zh.pdf - | perl -CSD -MUnicode::Normalize -pe 's/([\x{2F00}-\x{2FD5}])/NFKC($1)/ge' > zh.txt
for text in "IMU 标定验收报告" "验收不合格" "总体结论" "会话" "产品编号" "日期与时间" "转位方案：short" \
  "外框" "内框" "签署" "标定人" "审核人（质量）" "批准人" "标定参数" "陀螺标度因数" "加速度计安装误差" \
  "内框杆臂" "不合格 σ" "滤波器诊断" "逆向" "正向" "收敛过程：零偏" "数据时间 (s)" "传感器噪声" \
  "Allan 标准差" "回溯，3 轮" "张工"; do
  grep -qF "$text" zh.txt || fail "no \"$text\" in the report"
done
grep -Eq "^ *温度 +日志中没有$" zh.txt || fail "no temperature row: $(grep 温度 zh.txt)"
[ "$(grep -Ec ' 合格 *$' zh.txt)" -gt 0 ] || fail "no row marked 合格"
# Parameter names, units and limits stay as they are.
for text in "gyro.scale.x" "accel.misalignment.yz" "outer_lever.z" "deg/h" "arcsec" "ug/g^2" "σ ≤ 0.01; |Δ| ≤ 0.02"; do
  grep -qF "$text" zh.txt || fail "no \"$text\" in the report"
done
# 页 is in the CJK Radicals Supplement too (U+2EDA), which NFKC keeps.
grep -Eq "第 1 .，共 6 .$" zh.txt || fail "no page footer"
grep -Eq "[0-9]{4}年[0-9]{1,2}月[0-9]{1,2}日 [0-9:]{8} \(UTC\)" zh.txt || fail "date not in the Chinese form"
# No English left where a heading or a verdict was.
for text in "Session" "Sign-off" "Calibrated parameters" "ACCEPTED" "REJECTED" "PASS" "FAIL" "Figure"; do
  if grep -qw "$text" zh.txt; then fail "\"$text\" still English"; fi
done
# The Chinese font, embedded; no Japanese forms from fontconfig's fallback.
pdffonts zh.pdf > fonts.txt
grep -Eq "^NotoSansCJKsc-Regular +CID TrueType +Identity-H +yes" fonts.txt || fail "Noto Sans CJK SC not embedded: $(cat fonts.txt)"
if grep -q "NotoSansCJKjp" fonts.txt; then fail "Japanese glyph forms: $(cat fonts.txt)"; fi

pdftoppm -png -r 60 -f 1 -l 2 zh.pdf "$shots/report_zh_CN_page"

# An unknown language is refused before the computation, in English.
expect_exit 2 "$rinscal" "${sim[@]}" --report x.pdf --language fr
grep -q "^rinscal: --language fr: unknown language (known: en, zh_CN)" err.txt || fail "$(cat err.txt)"
[ ! -e x.pdf ] || fail "a report for an unknown language"
"$rinscal" --batch --help > help.txt
grep -q -- "--language <LANG> .*Language of the --report PDF: en, zh_CN" help.txt || fail "--help does not list --language"
echo "zh_CN report ok"
