"""English/日本語: every user-visible string of the live view, in both languages.

Each key holds an (English, Japanese) pair, so a string cannot exist in one
language only. The paper's symbols (ζ, κ₁, b/a, f_q, …) and units stay the
same in both. ``lang=ja`` in the link selects Japanese.
"""

from __future__ import annotations

__all__ = ["LANGS", "LANG_NAMES", "TEXT", "lang_or_default", "tr"]

LANGS = ("en", "ja")
#: How each language names itself in the switch (the same in both languages).
LANG_NAMES = {"en": "English", "ja": "日本語"}

TEXT: dict[str, tuple[str, str]] = {
    # page (page_title is repeated in assets/suspdash.js, which sets document.title)
    "page_title": ("suspdash: LQ optimal suspension regulator",
                   "suspdash: LQ 最適サスペンション レギュレータ"),
    "title": ("suspdash: LQ optimal regulator of a vehicle suspension",
              "suspdash: 車両サスペンションの LQ 最適レギュレータ"),
    "intro": ("A 1-DOF sprung mass under a half-sine axle force, with the optimal regulator "
              "minimising J = ∫(yᵀWy + uᵀRu)dt, R = a, W = b·I. Drag a slider: every plot "
              "follows.",
              "正弦半波の車軸力を受ける 1 自由度ばね上質量と、J = ∫(yᵀWy + uᵀRu)dt "
              "(R = a, W = b·I) を最小にする最適レギュレータ。スライダを動かすと全ての"
              "グラフが追従します。"),
    "footer": ("Equations (2·1)–(4·4) as derived, with the paper's misprints corrected "
               "(see the Equations tab and docs/errata.md).",
               "式 (2·1)–(4·4) は導出どおりに計算し、論文の誤植は訂正しています"
               "(「数式」タブと docs/errata.md を参照)。"),
    "language": ("Language", "言語"),
    "parameters": ("Parameters", "パラメータ"),
    "presets": ("Presets: the paper's Table 4-1", "プリセット: 論文の表 4-1"),
    "defaults": ("Defaults", "初期値"),
    "readouts": ("Readouts", "数値"),
    "tab_live": ("Live plots", "ライブ表示"),
    "tab_paper": ("Paper figures", "論文の図"),
    "tab_equations": ("Equations", "数式"),
    # controls
    "what_zeta": ("damping ratio of the passive system", "原系の減衰比"),
    "what_m": ("sprung mass", "ばね上質量"),
    "what_f_n": ("natural frequency of the passive system", "原系の固有振動数"),
    "what_ba": ("weight ratio: output (acceleration) over control energy",
                "重み比: 出力 (加速度) と制御エネルギーの比"),
    "what_f_in": ("half-sine input frequency, τ = 1/(2 f_in)",
                  "正弦半波の入力振動数, τ = 1/(2 f_in)"),
    "what_Z": ("half-sine force amplitude", "正弦半波の力の振幅"),
    "toggle": (" regulator on (off = b/a = 0, the passive system)",
               " レギュレータ オン (オフ = b/a = 0, 原系)"),
    "ba_off": ("= 0 kg² (regulator off)", "= 0 kg² (レギュレータ オフ)"),
    "preset_name": ("Fig. {fig}", "図 {fig}"),
    "preset_title": ("b/a = {ba}, f_in = {f_in} Hz (m = 300 kg, f_n = 1 Hz, ζ = 0.3, "
                     "Z = 29.42 N)",
                     "b/a = {ba}, f_in = {f_in} Hz (m = 300 kg, f_n = 1 Hz, ζ = 0.3, "
                     "Z = 29.42 N)"),
    "preset_no_control": ("0 (no control)", "0 (制御なし)"),
    "defaults_title": ("ζ = 0.3, m = 300 kg, f_n = 1 Hz, b/a = 10⁵ kg², f_in = 2 Hz, "
                       "Z = 29.42 N",
                       "ζ = 0.3, m = 300 kg, f_n = 1 Hz, b/a = 10⁵ kg², f_in = 2 Hz, "
                       "Z = 29.42 N"),
    # sweep animation
    "sweep": ("Sweep b/a", "b/a を掃引"),
    "play": ("▶ Play", "▶ 再生"),
    "pause": ("⏸ Pause", "⏸ 一時停止"),
    "speed": ("speed", "速さ"),
    "speed_slow": ("slow", "遅い"),
    "speed_normal": ("normal", "普通"),
    "speed_fast": ("fast", "速い"),
    # export
    "export": ("Download", "ダウンロード"),
    "export_csv": ("CSV (zip, one file per plot)", "CSV (zip, グラフごとのファイル)"),
    "export_json": ("JSON", "JSON"),
    "export_html": ("HTML report (works offline)", "HTML レポート (オフラインで表示可)"),
    # messages
    "msg_head": ("Some values were not accepted:", "受け付けられなかった値があります:"),
    "msg_rejected": ("{label} = {shown} rejected: allowed {allowed}",
                     "{label} = {shown} は範囲外または無効です: 許容範囲 {allowed}"),
    "msg_keep": ("; keeping the previous value", "; 直前の値を使います"),
    "msg_default": ("; using the default {fallback}", "; 初期値 {fallback} を使います"),
    "msg_missing": ("{label} missing from the link: using the default {fallback}",
                    "{label} がリンクにありません: 初期値 {fallback} を使います"),
    "msg_repeated": ("{label} given {n} times: using the last, {value}",
                     "{label} が {n} 回指定されています: 最後の値 {value} を使います"),
    "msg_too_long": ("the link's query string is too long ({n} characters); all parameters "
                     "reset to their defaults",
                     "リンクのクエリ文字列が長すぎます ({n} 文字); 全てのパラメータを"
                     "初期値に戻しました"),
    "msg_choice": ("{key} = {shown} rejected: allowed {allowed}; using {fallback}",
                   "{key} = {shown} は無効です: 許容値 {allowed}; {fallback} を使います"),
    "range": ("{lo} to {hi} {unit}", "{lo} 〜 {hi} {unit}"),
    "range_zero": ("0 (no control) or {text}", "0 (制御なし) または {text}"),
    "dimensionless": ("(dimensionless)", "(無次元)"),
    # readouts
    "ro_regulator": ("Regulator at the current b/a", "現在の b/a のレギュレータ"),
    "ro_response": ("Response to the half-sine force", "正弦半波の力に対する応答"),
    "ro_regulated": ("regulated", "制御あり"),
    "ro_passive": ("passive", "制御なし"),
    "ro_change": ("change", "変化"),
    "ro_off": ("0 (regulator off)", "0 (レギュレータ オフ)"),
    "ro_poles": ("λ₁, λ₂ (3·6)", "λ₁, λ₂ (3·6)"),
    "ro_critical": ("critical b/a (3·7)", "臨界 b/a (3·7)"),
    "ro_crit_never": ("never (ζ = 0: ζ_q < 1/√2)", "なし (ζ = 0: ζ_q < 1/√2)"),
    "ro_crit_zero": ("0 (ζ ≥ 1: passive poles already real)",
                     "0 (ζ ≥ 1: 原系の根が既に実根)"),
    "ro_under": ("underdamped", "不足減衰"),
    "ro_critdamped": ("critically damped", "臨界減衰"),
    "ro_over": ("overdamped", "過減衰"),
    "ro_peak_acc": ("peak |ẋ₂|", "|ẋ₂| の最大値"),
    "ro_rms_acc": ("RMS ẋ₂ (over the plotted window)", "ẋ₂ の実効値 (表示区間)"),
    "ro_stroke": ("stroke, peak |x₁|", "ストローク, |x₁| の最大値"),
    "ro_peak_u": ("peak control force |u|", "制御力 |u| の最大値"),
    "ro_settling": ("settling time (2 % of peak ẋ₂)", "整定時間 (ẋ₂ 最大値の 2 %)"),
    "ro_window": ("> window", "> 表示区間"),
    # figures: locus
    "locus_title": ("Pole locus over b/a (3·6)", "b/a に対する根軌跡 (3·6)"),
    "locus_branch": ("{lam} over b/a", "b/a に対する {lam}"),
    "passive_poles": ("passive poles", "原系の根"),
    "current_ba": ("current b/a", "現在の b/a"),
    "critical_ba": ("critical b/a (3·7)", "臨界 b/a (3·7)"),
    "critical_ba_is": ("critical b/a = {ba} kg²", "臨界 b/a = {ba} kg²"),
    "double_pole": ("double pole λ = {lam} rad/s", "重根 λ = {lam} rad/s"),
    "critical_never": ("critical b/a: never (ζ = 0)", "臨界 b/a: なし (ζ = 0)"),
    "critical_zero": ("critical b/a: real from b/a = 0 (ζ ≥ 1)",
                      "臨界 b/a: b/a = 0 から実根 (ζ ≥ 1)"),
    "regulator_off": ("regulator off (b/a = 0)", "レギュレータ オフ (b/a = 0)"),
    "markers": ("markers: b/a = {chips} kg²", "マーカー: b/a = {chips} kg²"),
    "marker_trace": ("b/a markers", "b/a のマーカー"),
    "passive_pole_hover": ("passive pole", "原系の根"),
    # figures: κ
    "kappa_title": ("Gains κ₁, κ₂ against b/a (3·3)", "b/a に対するゲイン倍率 κ₁, κ₂ (3·3)"),
    "current": ("current", "現在"),
    "critical": ("critical {ba} kg²", "臨界 {ba} kg²"),
    "kappa2_unbounded": ("κ₂ unbounded: c = 2ζmω = 0 at ζ = 0",
                         "κ₂ は発散: ζ = 0 では c = 2ζmω = 0"),
    # figures: acceleration
    "accel_title": ("Acceleration ẋ₂ under the pulse (4·3)",
                    "正弦半波入力時のばね上加速度 ẋ₂ (4·3)"),
    "uncontrolled": ("uncontrolled (b/a = 0)", "制御なし (b/a = 0)"),
    "with_regulator": ("with regulator", "レギュレータあり"),
    "with_regulator_off": ("with regulator (off: b/a = 0)", "レギュレータあり (オフ: b/a = 0)"),
    "axle_force": ("axle force f", "車軸力 f"),
    # design tab (issue 7)
    "tab_design": ("Design", "設計"),
    "d_intro": ("Beyond the paper: the paper's cost prices the acceleration the passive "
                "spring and damper would cause (y = Cx); the passenger feels the true "
                "acceleration ẋ₂, which includes u/m. Compare the regulators, their comfort "
                "by ISO 2631-1 and their frequency response.",
                "論文の範囲を越えて: 論文の評価関数は原系のばねとダンパによる加速度 (y = Cx) "
                "を評価するが、乗員が感じるのは u/m を含む真の加速度 ẋ₂ である。"
                "レギュレータ同士を、ISO 2631-1 による乗り心地と周波数応答で比べる。"),
    "d_form": ("Cost", "評価関数"),
    "d_form_paper": ("(a) the paper's: y = Cx", "(a) 論文: y = Cx"),
    "d_form_true": ("(b) true acceleration ẋ₂ (with u/m)", "(b) 真の加速度 ẋ₂ (u/m を含む)"),
    "d_form_stroke": ("(c) (b) + stroke weight σ", "(c) (b) + ストローク重み σ"),
    "d_sigma": ("stroke weight ratio, q_s = σ·b·ω⁴; used by (c)",
                "ストローク重み比, q_s = σ·b·ω⁴; (c) で使用"),
    "d_zeta_min": ("minimum damping ratio", "最小減衰比"),
    "d_ts": ("maximum settling time (Re λ ≤ −4.6/T_s)", "最大整定時間 (Re λ ≤ −4.6/T_s)"),
    "d_wk": (" show the ISO 2631-1 Wk weighting", " ISO 2631-1 の Wk 重みを表示"),
    "d_passive": ("passive (b/a = 0)", "制御なし (b/a = 0)"),
    "d_paper": ("(a) the paper's regulator", "(a) 論文のレギュレータ"),
    "d_chosen_paper": ("(a) the paper's regulator", "(a) 論文のレギュレータ"),
    "d_chosen_true": ("(b) true-acceleration regulator", "(b) 真の加速度のレギュレータ"),
    "d_chosen_stroke": ("(c) true acceleration + stroke", "(c) 真の加速度 + ストローク"),
    "d_locus_title": ("Pole locus of the chosen cost over b/a", "選んだ評価関数の根軌跡 (b/a)"),
    "d_accel_title": ("Acceleration ẋ₂ under the pulse", "正弦半波入力時の加速度 ẋ₂"),
    "d_weighted_title": ("Wk-weighted acceleration (ISO 2631-1)",
                         "Wk 重み付き加速度 (ISO 2631-1)"),
    "d_freq_title": ("Frequency response |ẍ₂/f| and the pulse's spectrum",
                     "周波数応答 |ẍ₂/f| と入力パルスのスペクトル"),
    "d_spectrum": ("half-sine spectrum |F| (right axis)", "正弦半波のスペクトル |F| (右軸)"),
    "d_settle_note": ("T_s = {ts} s: Re λ = {re} 1/s", "T_s = {ts} s: Re λ = {re} 1/s"),
    "d_zeta_note": ("shaded: ζ < {z} or too slow", "網掛け: ζ < {z} または遅すぎる"),
    "d_ro_caption": ("Regulators at b/a = {ba} kg², and comfort over the plotted window",
                     "b/a = {ba} kg² のレギュレータと表示区間の乗り心地"),
    "d_crest": ("crest factor", "波高率"),
    "d_band": ("ISO 2631-1 comfort reaction", "ISO 2631-1 の快適性の目安"),
    # ISO 2631-1:1997 Annex C comfort reactions (suspdash.comfort.COMFORT_BANDS' names);
    # the English is the standard's wording
    "band_not_uncomfortable": ("not uncomfortable", "不快でない"),
    "band_a_little_uncomfortable": ("a little uncomfortable", "少し不快"),
    "band_fairly_uncomfortable": ("fairly uncomfortable", "かなり不快"),
    "band_uncomfortable": ("uncomfortable", "不快"),
    "band_very_uncomfortable": ("very uncomfortable", "非常に不快"),
    "band_extremely_uncomfortable": ("extremely uncomfortable", "極めて不快"),
}


def lang_or_default(lang) -> str:
    """``lang`` if it is a supported language code, else ``"en"``."""
    return lang if lang in LANGS else "en"


def tr(lang: str, key: str, /, **kw) -> str:
    """The string ``key`` in ``lang`` (English when ``lang`` is unknown), formatted."""
    text = TEXT[key][1 if lang == "ja" else 0]
    return text.format(**kw) if kw else text
