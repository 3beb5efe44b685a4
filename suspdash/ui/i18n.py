"""English/日本語: every user-visible string of the UI, in both languages, and the one ``tr``.

Each key holds an (English, Japanese) pair, so a string cannot exist in one
language only. The paper's symbols (ζ, κ₁, b/a, f_q, …) and units stay the
same in both. ``lang=ja`` in the link selects Japanese.

:data:`TEXT` is one table, written in three sections whose keys cannot collide
(checked on import):

- the live view, the design tab and the messages: no prefix (``d_`` design tab,
  ``ro_`` readouts, ``msg_`` messages, ``band_`` ISO 2631-1 comfort bands);
- ``p_``: the paper's figures (:mod:`.paper` reads them through
  ``strings(lang, "p_")``, by the key without its prefix);
- ``eq_``: the Equations panel and its errata (:mod:`.equations`).

A key chosen at run time is spelled out in full where it is chosen (e.g.
``design.FORM_NAMES``), so that tests/test_i18n.py finds every key in the
source and fails on one that nothing reads.
"""

from __future__ import annotations

__all__ = ["LANGS", "LANG_NAMES", "TEXT", "lang_or_default", "strings", "tr"]

LANGS = ("en", "ja")
#: How each language names itself in the switch (the same in both languages).
LANG_NAMES = {"en": "English", "ja": "日本語"}

#: The live view, the design tab, the messages and the comfort bands.
_LIVE: dict[str, tuple[str, str]] = {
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
    # the page's header in its first paint, while the scripts load (app.py)
    "loading": ("Loading the plots…", "グラフを読み込んでいます…"),
    "footer": ("Equations (2·1)–(4·4) as derived, with the paper's misprints corrected: each "
               "next to its equation on the Equations tab, and all in the errata below.",
               "式 (2·1)–(4·4) は導出どおりに計算し、論文の誤植は訂正しています。"
               "各誤植は「数式」タブの該当する式の横に、全ては下の正誤表にあります。"),
    "errata_title": ("Errata: the paper's misprints", "正誤表: 論文の誤植"),
    "errata_intro": ("Each printed equation that disagrees with its derivation, and why; "
                     "every number here comes from the derivation.",
                     "導出と一致しない印刷された式とその理由。ここでの数値はすべて導出した式に"
                     "よります。"),
    "language": ("Language", "言語"),
    "present": ("Presentation mode", "プレゼンテーション表示"),
    "present_title": ("Large type, the b/a slider and the three plots on one screen, in full "
                      "screen; the link keeps it",
                      "大きな文字で b/a スライダと三つのグラフを一画面に、全画面で表示します。"
                      "リンクにも残ります"),
    "more_controls": ("All parameters", "すべてのパラメータ"),
    "more_controls_bar": ("All parameters", "すべてのパラメータ"),   # the phone's b/a bar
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
    "ba_off": ("0 kg² (regulator off)", "0 kg² (レギュレータ オフ)"),
    "preset_name": ("Fig. {fig}", "図 {fig}"),
    "preset_title": ("b/a = {ba}, f_in = {f_in} Hz (m = 300 kg, f_n = 1 Hz, ζ = 0.3, "
                     "Z = 29.42 N)",
                     "b/a = {ba}, f_in = {f_in} Hz (m = 300 kg, f_n = 1 Hz, ζ = 0.3, "
                     "Z = 29.42 N)"),
    "preset_no_control": ("0 (no control)", "0 (制御なし)"),
    "defaults_title": ("ζ = 0.3, m = 300 kg, f_n = 1 Hz, b/a = {ba}, f_in = 2 Hz, "
                       "Z = 29.42 N",
                       "ζ = 0.3, m = 300 kg, f_n = 1 Hz, b/a = {ba}, f_in = 2 Hz, "
                       "Z = 29.42 N"),
    # sweep animation
    "sweep": ("Sweep b/a", "b/a を掃引"),
    "play": ("Play", "再生"),           # the icons are drawn (assets/style.css)
    "pause": ("Pause", "一時停止"),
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
    "msg_close": ("Close this message", "このメッセージを閉じる"),
    "notice_preset": ("{preset} also set {changes}.",
                      "{preset} は次の値も設定しました: {changes}。"),
    "notice_change": ("{label} = {value} (was {before})", "{label} = {value}（変更前 {before}）"),
    "notice_sep": (", ", "、"),
    "notice_close": ("Close this notice", "このお知らせを閉じる"),
    "empty_value": ("'' (empty)", "''（空欄）"),
    "not_a_number": ("(not a number)", "（数値ではありません）"),
    "msg_keep": ("; keeping {value}", "; {value} のままにします"),
    "msg_default": ("; using the default {fallback}", "; 初期値 {fallback} を使います"),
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
    "markers": ("markers by b/a [kg²]: {chips}", "マーカーの b/a [kg²]: {chips}"),
    "marker_trace": ("b/a markers", "b/a のマーカー"),
    "passive_pole_hover": ("passive pole", "原系の根"),
    # figures: κ
    "kappa_title": ("Gains κ₁, κ₂ against b/a (3·3)", "b/a に対するゲイン倍率 κ₁, κ₂ (3·3)"),
    "current": ("current", "現在"),
    # two lines: beside its line it stays clear of the axis' tick labels
    "critical": ("critical<br>{ba} kg²", "臨界<br>{ba} kg²"),
    "kappa2_unbounded": ("κ₂ unbounded: c = 2ζmω = 0 at ζ = 0",
                         "κ₂ は発散: ζ = 0 では c = 2ζmω = 0"),
    "kappa2_too_large": ("κ₂ not drawn: beyond {top} at ζ = {zeta}",
                         "κ₂ は描けません: ζ = {zeta} では {top} を超えます"),
    # figures: acceleration
    "accel_title": ("Acceleration ẋ₂ under the pulse (4·3)",
                    "正弦半波入力時のばね上加速度 ẋ₂ (4·3)"),
    "uncontrolled": ("uncontrolled (b/a = 0)", "制御なし (b/a = 0)"),
    "with_regulator": ("with regulator", "レギュレータあり"),
    "with_regulator_off": ("with regulator (off: b/a = 0)", "レギュレータあり (オフ: b/a = 0)"),
    "axle_force": ("axle force f", "車軸力 f"),
    # text alternatives of the plots (describe.py): what a screen reader says of a graph
    "alt_locus": ("{title}: the closed-loop poles as b/a goes from {lo} to {hi} kg². {now} "
                  "Passive poles: {passive} rad/s. {critical}",
                  "{title}: b/a を {lo} から {hi} kg² まで変えたときの閉ループ系の根。{now}"
                  "原系の根: {passive} rad/s。{critical}"),
    "alt_locus_now": ("At b/a = {ba} kg² the poles are λ₁, λ₂ = {poles} rad/s.",
                      "b/a = {ba} kg² のとき根は λ₁, λ₂ = {poles} rad/s。"),
    "alt_off": ("Regulator off (b/a = 0): the poles are the passive ones.",
                "レギュレータ オフ (b/a = 0): 根は原系の根です。"),
    "alt_critical": ("The poles meet on the real axis at the critical b/a = {ba} kg².",
                     "根は臨界 b/a = {ba} kg² で実軸上に重なります。"),
    "alt_critical_none": ("Critical b/a: {text}.", "臨界 b/a: {text}。"),
    "alt_kappa": ("{title}, for b/a from {lo} to {hi} kg². At b/a = {ba} kg²: κ₁ = {k1}, "
                  "κ₂ = {k2}.",
                  "{title}。b/a は {lo} から {hi} kg² まで。b/a = {ba} kg² のとき κ₁ = {k1}, "
                  "κ₂ = {k2}。"),
    "alt_accel": ("{title}, for f_in = {f_in} Hz and Z = {Z} N: peak |ẋ₂| = {ctrl} m/s² with "
                  "the regulator, {passive} m/s² without it ({change}).",
                  "{title}。f_in = {f_in} Hz, Z = {Z} N。|ẋ₂| の最大値はレギュレータありで "
                  "{ctrl} m/s²、制御なしで {passive} m/s² ({change})。"),
    "alt_accel_off": ("{title}, for f_in = {f_in} Hz and Z = {Z} N: regulator off (b/a = 0), "
                      "peak |ẋ₂| = {passive} m/s².",
                      "{title}。f_in = {f_in} Hz, Z = {Z} N。レギュレータ オフ (b/a = 0)、"
                      "|ẋ₂| の最大値 {passive} m/s²。"),
    # design tab (beyond the paper)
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
    "d_freq_title": ("Frequency response |ẋ₂/f| and the pulse's spectrum",
                     "周波数応答 |ẋ₂/f| と入力パルスのスペクトル"),
    "d_spectrum": ("half-sine spectrum |F| (right axis)", "正弦半波のスペクトル |F| (右軸)"),
    "d_settle_note": ("T_s = {ts} s: Re λ = {re} 1/s", "T_s = {ts} s: Re λ = {re} 1/s"),
    "d_zeta_note": ("shaded: ζ < {z} or too slow", "網掛け: ζ < {z} または遅すぎる"),
    "d_ro_caption": ("Regulators at b/a = {ba} kg², and comfort (ISO 2631-1) over T = {T} s "
                     "from the pulse's onset (the plotted window)",
                     "b/a = {ba} kg² のレギュレータと、パルス開始から T = {T} s (表示区間) "
                     "の乗り心地 (ISO 2631-1)"),
    "d_aw": ("a_w over T", "T での a_w"),
    "d_vdv": ("VDV over T", "T での VDV"),
    "d_ro_note": ("a_w is an RMS over T: for a pulse it falls as 1/√T when the window grows. "
                  "VDV = (∫a_w⁴dt)^¼ stops growing once the motion has died out, so it does "
                  "not depend on the window: the standard's measure for shocks (ISO 2631-1, "
                  "6.3.2).",
                  "a_w は T での実効値であり、パルスに対しては区間を長くすると 1/√T で小さく"
                  "なる。VDV = (∫a_w⁴dt)^¼ は振動が収まると増えなくなるため区間によらない。"
                  "衝撃に対する規格の評価量である (ISO 2631-1, 6.3.2)。"),
    "d_ro_file": ("Regulators and their comfort (ISO 2631-1)",
                  "レギュレータとその乗り心地 (ISO 2631-1)"),
    "d_regulator": ("regulator", "レギュレータ"),
    "report_link": ("This state in the dashboard:", "この状態をダッシュボードで開く:"),
    "d_crest": ("crest factor", "波高率"),
    "d_band": ("ISO 2631-1 comfort reaction", "ISO 2631-1 の快適性の目安"),
    # the Design tab's text alternatives (describe.py)
    "d_alt_locus": ("{title}: {form}. At b/a = {ba} kg² its poles are {chosen} rad/s; "
                    "the paper's regulator {paper} rad/s; passive {passive} rad/s.",
                    "{title}: {form}。b/a = {ba} kg² での根は {chosen} rad/s、"
                    "論文のレギュレータ {paper} rad/s、制御なし {passive} rad/s。"),
    "d_alt_accel": ("{title}: peak |ẋ₂| = {chosen} m/s² with {form}, {paper} m/s² with the "
                    "paper's regulator, {passive} m/s² passive.",
                    "{title}: |ẋ₂| の最大値は {form} で {chosen} m/s²、論文のレギュレータで "
                    "{paper} m/s²、制御なしで {passive} m/s²。"),
    "d_alt_weighted": ("{title}: weighted RMS a_w = {chosen} m/s² with {form}, {paper} m/s² "
                       "with the paper's regulator, {passive} m/s² passive.",
                       "{title}: 重み付き実効値 a_w は {form} で {chosen} m/s²、論文の"
                       "レギュレータで {paper} m/s²、制御なしで {passive} m/s²。"),
    "d_alt_frequency": ("{title}: the largest |ẋ₂/f| is {chosen} 1/kg at {f_chosen} Hz with "
                        "{form}, {paper} 1/kg at {f_paper} Hz with the paper's regulator, "
                        "{passive} 1/kg at {f_passive} Hz passive.",
                        "{title}: |ẋ₂/f| の最大値は {form} で {chosen} 1/kg ({f_chosen} Hz)、"
                        "論文のレギュレータで {paper} 1/kg ({f_paper} Hz)、制御なしで "
                        "{passive} 1/kg ({f_passive} Hz)。"),
    # ISO 2631-1:1997 Annex C comfort reactions (suspdash.comfort.COMFORT_BANDS' names);
    # the English is the standard's wording
    "band_not_uncomfortable": ("not uncomfortable", "不快でない"),
    "band_a_little_uncomfortable": ("a little uncomfortable", "少し不快"),
    "band_fairly_uncomfortable": ("fairly uncomfortable", "かなり不快"),
    "band_uncomfortable": ("uncomfortable", "不快"),
    "band_very_uncomfortable": ("very uncomfortable", "非常に不快"),
    "band_extremely_uncomfortable": ("extremely uncomfortable", "極めて不快"),
}

#: The paper's figures (suspdash/ui/paper.py reads them as strings(lang, "p_")).
_PAPER: dict[str, tuple[str, str]] = {
    "p_fig": ("Fig. {key}  {what}", "図{key}  {what}"),
    # titles
    "p_t_2-1": ("v, w against b/a (2·7), (2·8)", "b/a に対する v, w (2·7), (2·8)"),
    "p_t_3-1": ("Root locus over b/a (3·6)", "b/a に対する根軌跡 (3·6)"),
    "p_t_3-2": ("f_q, ζ_q against κ₁ (3·8), (3·9)", "κ₁ に対する f_q, ζ_q (3·8), (3·9)"),
    "p_t_3-3": ("f_q, ζ_q, f_dq against b/a (3·8)–(3·10)",
                "b/a に対する f_q, ζ_q, f_dq (3·8)–(3·10)"),
    "p_t_3-4": ("κ₂ against κ₁: a hyperbola (3·11)", "κ₁ に対する κ₂: 双曲線 (3·11)"),
    "p_t_3-5": ("κ₁, κ₂ against b/a (3·3)", "b/a に対する κ₁, κ₂ (3·3)"),
    "p_t_3-6": ("ζ_q of the undamped system, ζ = 0 (3·12)", "非減衰系 (ζ = 0) の ζ_q (3·12)"),
    "p_t_3-7": ("κ₂, ζ_q against ζ at b/a = {ba} kg² (3·3), (3·9)",
                "b/a = {ba} kg² での ζ に対する κ₂, ζ_q (3·3), (3·9)"),
    "p_t_3-6_file": ("ζ_q of the undamped system (3·12)", "非減衰系の ζ_q (3·12)"),
    "p_t_3-7_file": ("κ₂, ζ_q against ζ (3·3), (3·9)", "ζ に対する κ₂, ζ_q (3·3), (3·9)"),
    "p_t_4_file": ("Acceleration ẋ₂ (4·3)", "ばね上加速度 ẋ₂ (4·3)"),
    "p_t_4": ("Acceleration ẋ₂: b/a = {ba} kg², f_in = {f_in} Hz (4·3)",
              "ばね上加速度 ẋ₂: b/a = {ba} kg², f_in = {f_in} Hz (4·3)"),
    # axes
    "p_ax_ba": ("weight ratio b/a [kg²]", "重み比 b/a [kg²]"),
    "p_ax_v": ("v [s/m²]", "v [s/m²]"),
    "p_ax_w": ("w [s²/m²]", "w [s²/m²]"),
    "p_ax_re": ("real part Re λ [rad/s]", "実部 Re λ [rad/s]"),
    "p_ax_im": ("imaginary part Im λ [rad/s]", "虚部 Im λ [rad/s]"),
    "p_ax_kappa": ("gain multipliers κ₁, κ₂ [–]", "倍率 κ₁、κ₂ [–]"),
    "p_ax_kappa1": ("stiffness multiplier κ₁ [–]", "ばね定数倍率 κ₁ [–]"),
    "p_ax_kappa2": ("damping multiplier κ₂ [–]", "減衰比倍率 κ₂ [–]"),
    "p_ax_freq": ("f_q, f_dq [Hz]", "f_q, f_dq [Hz]"),
    "p_ax_zq": ("damping ratio ζ_q [–]", "減衰比 ζ_q [–]"),
    "p_ax_zq_short": ("ζ_q [–]", "ζ_q [–]"),
    "p_ax_fq_short": ("f_q [Hz]", "f_q [Hz]"),
    "p_ax_kappa2_short": ("κ₂ [–]", "κ₂ [–]"),
    "p_ax_zeta": ("passive damping ratio ζ [–]", "原系の減衰比 ζ [–]"),
    "p_ax_t": ("time t [s]", "時間 t [s]"),
    "p_ax_acc": ("acceleration ẋ₂ [m/s²]", "ばね上加速度 ẋ₂ [m/s²]"),
    # traces
    "p_v": ("v (2·7)", "v (2·7)"),
    "p_w": ("w (2·8)", "w (2·8)"),
    "p_branch1": ("branch λ₁", "λ₁ の軌跡"),
    "p_branch2": ("branch λ₂", "λ₂ の軌跡"),
    "p_passive_poles": ("passive (b/a = 0)", "原系 (b/a = 0)"),
    "p_current_poles": ("current b/a", "現在の b/a"),
    "p_double_pole": ("critical b/a (3·7)", "臨界 b/a (3·7)"),
    "p_f_q": ("f_q (3·8)", "f_q (3·8)"),
    "p_f_dq": ("f_dq (3·10)", "f_dq (3·10)"),
    "p_zeta_q": ("ζ_q (3·9)", "ζ_q (3·9)"),
    "p_kappa1": ("κ₁ = k₁/k (3·3)", "κ₁ = k₁/k (3·3)"),
    "p_kappa2": ("κ₂ = k₂/c (3·3)", "κ₂ = k₂/c (3·3)"),
    "p_hyperbola": ("branch of (3·11), b/a ≥ 0", "(3·11) の双曲線の一分支 (b/a ≥ 0)"),
    "p_asymptote": ("45° asymptote κ₂ = κ₁ + 1/(4ζ²)", "45° の漸近線 κ₂ = κ₁ + 1/(4ζ²)"),
    "p_zq_undamped": ("ζ_q at ζ = 0 (3·12)", "ζ = 0 での ζ_q (3·12)"),
    "p_regulated": ("with regulator", "レギュレータ付き"),
    "p_regulated_off": ("with regulator (off: b/a = 0)", "レギュレータ付き (オフ: b/a = 0)"),
    "p_uncontrolled": ("uncontrolled (b/a = 0)", "制御なし (b/a = 0)"),
    "p_current_ba": ("current b/a = {ba} kg²", "現在の b/a = {ba} kg²"),
    "p_current_zeta": ("current ζ = {zeta}", "現在の ζ = {zeta}"),
    # hover
    "p_h_current": ("current", "現在値"),
    "p_h_passive": ("passive pole", "原系の特性根"),
    "p_h_double": ("double pole", "重根"),
    # lines and notes
    "p_critical": ("critical b/a", "臨界 b/a"),
    "p_current": ("current", "現在値"),
    "p_limit": ("limit 1/√2 ≈ 0.7071 (b/a → ∞)", "極限 1/√2 ≈ 0.7071 (b/a → ∞)"),
    "p_zq_one": ("ζ_q = 1: critically damped", "ζ_q = 1: 臨界減衰"),
    "p_zq_passive": ("ζ_q = ζ (no control)", "ζ_q = ζ (制御なし)"),
    "p_pulse": ("half-sine force,<br>τ = {tau} s", "正弦半波の入力<br>(τ = {tau} s)"),
    "p_k2_unbounded": ("κ₂ unbounded at ζ = 0: c = 2ζmω = 0",
                       "ζ = 0 では κ₂ は無限大: c = 2ζmω = 0"),
    "p_k2_zero": ("regulator off (b/a = 0): κ₂ = 0 for every ζ",
                  "レギュレータ オフ (b/a = 0): 全ての ζ で κ₂ = 0"),
    "p_off_view": ("λ₂ = {lam} rad/s (off view)", "λ₂ = {lam} rad/s (表示範囲外)"),
    # captions
    "p_c_2-1": ("{eq} Values for a = 1 N⁻²s⁻¹ (P scales with a, the gains do not); the printed "
                "(2·8) and (2·10) misplace R₂'s radical, R₂ is as derived (errata at the foot "
                "of the page). {now}",
                "{eq} a = 1 N⁻²s⁻¹ の場合の値 (P は a に比例し、ゲインは a によらない)。"
                "印刷された (2·8)、(2·10) は R₂ の根号の範囲が誤っており、導出どおりの R₂ "
                "を用いる (ページ末尾の正誤表)。{now}"),
    "p_c_2-1_now": ("At the current b/a = {ba} kg²: v = {v} s/m², w = {w} s²/m².",
                    "現在の b/a = {ba} kg² では v = {v} s/m²、w = {w} s²/m²。"),
    "p_c_3-1": ("{eq} As b/a grows the poles leave the passive pair; Im λ₁ rises while R₁ < "
                "1/(4ζ²) (only if ζ < 1/2), then falls to 0 at the critical b/a, beyond which "
                "both poles are real. {crit} Equal scales on both axes.",
                "{eq} b/a と共に特性根は原系の位置から離れる。Im λ₁ は R₁ < 1/(4ζ²) の間 (ζ < "
                "1/2 の場合のみ) 上昇した後に減少し、臨界 b/a で 0 となり、"
                "それを越えると両根とも実数になる。{crit}両軸は等尺。"),
    "p_c_3-1_crit": ("Here the critical b/a is {ba} kg² (double pole λ = {lam} rad/s).",
                     "この場合の臨界 b/a は {ba} kg² (重根 λ = {lam} rad/s)。"),
    "p_c_3-1_outside": ("Here the critical b/a is {ba} kg², outside the range shown.",
                        "この場合の臨界 b/a は {ba} kg² で、表示範囲の外にある。"),
    "p_c_3-1_never": ("At ζ = 0 the poles never turn real.", "ζ = 0 では特性根は実数にならない。"),
    "p_c_3-1_zero": ("At ζ ≥ 1 the poles are real from b/a = 0.",
                     "ζ ≥ 1 では b/a = 0 から特性根は実数。"),
    "p_c_3-2": ("{eq} κ₁ over the b/a range {lo}…{hi} kg² for m = {m} kg; f_q does not depend "
                "on ζ. "
                "The printed last form of (3·9) has 1 − 1/κ₁ for 1 − 1/(1 + κ₁) "
                "(errata at the foot of the page). {now}",
                "{eq} κ₁ の範囲は m = {m} kg で b/a = {lo}…{hi} kg² に対応する。f_q は ζ "
                "によらない。印刷された (3·9) の最後の形は 1 − 1/(1 + κ₁) が 1 − 1/κ₁ "
                "となっている (ページ末尾の正誤表)。{now}"),
    "p_c_3-2_now": ("At the current b/a: κ₁ = {k1}, f_q = {fq} Hz, ζ_q = {zq}.",
                    "現在の b/a では κ₁ = {k1}、f_q = {fq} Hz、ζ_q = {zq}。"),
    "p_c_3-3": ("{eq} f_dq is 0 from the critical b/a on (ζ_q ≥ 1). {now}",
                "{eq} 臨界 b/a 以上 (ζ_q ≥ 1) では f_dq = 0。{now}"),
    "p_c_3-3_now": ("At the current b/a = {ba} kg²: f_q = {fq} Hz, ζ_q = {zq}, f_dq = {fdq} Hz.",
                    "現在の b/a = {ba} kg² では f_q = {fq} Hz、ζ_q = {zq}、f_dq = {fdq} Hz。"),
    "p_c_3-4": ("{eq} For ζ = {zeta}: (1/(2ζ²))(1 + 1/(8ζ²)) = {rhs}, and the asymptote passes "
                "through (0, 1/(4ζ²)) = (0, {c}) at 45° (equal scales). {now}",
                "{eq} ζ = {zeta} では (1/(2ζ²))(1 + 1/(8ζ²)) = {rhs} であり、漸近線は (0, "
                "1/(4ζ²)) = (0, {c}) を通る 45° の直線 (両軸は等尺)。{now}"),
    "p_c_3-4_zero": ("{eq} At ζ = 0, c = 2ζmω = 0 and κ₂ = k₂/c is unbounded: there is no curve "
                     "(ζR₂ stays finite, (2·14)).",
                     "{eq} ζ = 0 では c = 2ζmω = 0 のため κ₂ = k₂/c は無限大となり、"
                     "曲線は描けない (ζR₂ は有限、(2·14))。"),
    "p_c_3-4_now": ("Current point: κ₁ = {k1}, κ₂ = {k2}.", "現在点: κ₁ = {k1}、κ₂ = {k2}。"),
    "p_c_3-5": ("{eq} Both grow with b/a, as v and w do (Fig. 2-1). {now}",
                "{eq} κ₁、κ₂ とも b/a と共に増加し、v、w (図2-1) と同様に動く。{now}"),
    "p_c_3-5_now": ("At the current b/a = {ba} kg²: κ₁ = {k1}, κ₂ = {k2}.",
                    "現在の b/a = {ba} kg² では κ₁ = {k1}、κ₂ = {k2}。"),
    "p_c_3-6": ("{eq} The passive system without damping (ζ = 0, m = {m} kg; f_n does not "
                "enter); ζ_q stays below 1/√2 for every b/a. {now}",
                "{eq} 減衰のない原系 (ζ = 0、m = {m} kg。f_n にはよらない)。ζ_q は全ての b/a で "
                "1/√2 未満。{now}"),
    "p_c_3-6_now": ("At the current b/a = {ba} kg²: ζ_q = {zq}.",
                    "現在の b/a = {ba} kg² では ζ_q = {zq}。"),
    "p_c_3-7": ("{eq} κ₁ = {k1} and f_q = {fq} Hz do not depend on ζ; κ₂ falls and ζ_q rises "
                "with ζ. At the current ζ = {zeta}: κ₂ = {k2}, ζ_q = {zq}.",
                "{eq} κ₁ = {k1} と f_q = {fq} Hz は ζ によらない。ζ と共に κ₂ は減少し、ζ_q "
                "は増加する。現在の ζ = {zeta} では κ₂ = {k2}、ζ_q = {zq}。"),
    "p_c_4": ("{eq} The third term's factor is (π/τ)², not π/τ (errata at the foot of the "
              "page). Table 4-1: b/a = {ba} kg², f_in = {f_in} Hz (τ = {tau} s), with the "
              "current m = {m} kg, f_n = {f_n} Hz, ζ = {zeta}, Z = {Z} N. Peak |ẋ₂|: {pc} "
              "m/s² with the regulator, {pu} m/s² uncontrolled.",
              "{eq} 第三項の係数は π/τ ではなく (π/τ)² (ページ末尾の正誤表)。表4-1 の b/a = "
              "{ba} kg²、f_in = {f_in} Hz (τ = {tau} s) に、現在の m = {m} kg、f_n = {f_n} Hz、ζ "
              "= {zeta}、Z = {Z} N を用いる。|ẋ₂| の最大値はレギュレータ付きで {pc} m/s²、"
              "制御なしで {pu} m/s²。"),
    "p_c_4_off": (" Table 4-1 prints b/a = 0 for Fig. 4-5, so both curves coincide (left as "
                  "printed).",
                  "表4-1 では図4-5 の b/a が 0 と印刷されているため、二本の曲線は一致する "
                  "(印刷どおり)。"),
    "p_c_off": ("The regulator is off (b/a = 0).", "レギュレータはオフ (b/a = 0)。"),
    # columns
    "p_col_regulated": ("ẋ₂ with regulator [m/s²]", "ẋ₂ レギュレータ付き [m/s²]"),
    "p_col_uncontrolled": ("ẋ₂ uncontrolled [m/s²]", "ẋ₂ 制御なし [m/s²]"),
}

#: The Equations panel (suspdash/ui/equations.py): headings, notes and errata.
_EQUATIONS: dict[str, tuple[str, str]] = {
    "eq_intro": ("The regulator's closed form with the current numbers substituted, a = 1 (P "
                 "scales with a, the gains do not). Each equation is followed by the same with "
                 "numbers; where the paper's print disagrees with the derivation, the erratum is "
                 "shown next to the equation.",
                 "現在の数値を代入したレギュレータの閉形式解 (a = 1。P は a に比例し、"
                 "フィードバック係数は a によらない)。各式の下に数値を代入した式を示す。"
                 "印刷された式が導出と一致しない箇所には、その式の横に正誤を示す。"),
    # section titles
    "eq_t_given": ("Parameters, ω and β", "パラメータ, ω と β"),
    "eq_t_R": ("Constants R₁, R₂, R₃ of the Riccati solution (2·10), (2·14), (2·20)",
               "リカッチ方程式の解の定数 R₁, R₂, R₃ (2·10), (2·14), (2·20)"),
    "eq_t_P": ("Riccati solution P (2·6)–(2·9), a = 1", "リカッチ方程式の解 P (2·6)–(2·9), a = 1"),
    "eq_t_det": ("P is positive definite: |P| and F(ζ) (2·13), (2·23)",
                 "P の正定性: |P| と F(ζ) (2·13), (2·23)"),
    "eq_t_gains": ("Feedback gains k₁, k₂ (3·1)–(3·2)", "フィードバック係数 k₁, k₂ (3·1)–(3·2)"),
    "eq_t_kappa": ("Gain multipliers κ₁, κ₂ (3·3)", "フィードバック係数倍率 κ₁, κ₂ (3·3)"),
    "eq_t_Aq": ("Closed-loop system matrix A_q (3·4)–(3·5)",
                "レギュレータ付きのシステム行列 A_q (3·4)–(3·5)"),
    "eq_t_poles": ("Closed-loop poles λ₁,₂ (3·6)", "閉ループの特性根 λ₁,₂ (3·6)"),
    "eq_t_critical": ("Critical b/a: the poles turn real (3·7)",
                      "臨界 b/a: 特性根が実根になる点 (3·7)"),
    "eq_t_fq": ("Natural frequency f_q (3·8)", "固有振動数 f_q (3·8)"),
    "eq_t_zq": ("Damping ratio ζ_q (3·9)", "減衰比 ζ_q (3·9)"),
    "eq_t_fdq": ("Damped frequency f_dq (3·10)", "減衰固有振動数 f_dq (3·10)"),
    "eq_t_undamped": ("The undamped system (ζ = 0) at the same b/a (3·12)–(3·13)",
                      "同じ b/a での非減衰系 (ζ = 0) (3·12)–(3·13)"),
    "eq_t_limit": ("κ₂ over ζ_q for large ζ (3·14)", "ζ が大きいときの κ₂/ζ_q (3·14)"),
    "eq_t_laplace": ("Laplace transform of the response to the half-sine force (4·1)",
                     "正弦半波の力に対する応答のラプラス変換 (4·1)"),
    "eq_t_djk": ("Response constants D, J, K (4·2)", "応答の定数 D, J, K (4·2)"),
    "eq_t_accel": ("Sprung-mass acceleration ẋ₂ (4·3)–(4·4)", "ばね上加速度 ẋ₂ (4·3)–(4·4)"),
    # notes next to an equation
    "eq_n_off": ("regulator off (b/a = 0): every gain is 0 and the equations describe the "
                 "passive system",
                 "レギュレータ オフ (b/a = 0): フィードバック係数はすべて 0 で、各式は原系を表す"),
    "eq_n_R2_inf": ("ζ = 0: c = 0, so R₂ is unbounded; ζR₂ = R₃ stays finite (2·14)",
                    "ζ = 0 では c = 0 のため R₂ は発散する。ζR₂ = R₃ は有限 (2·14)"),
    "eq_n_zeta0_P": ("at ζ = 0, ζ(R₂ − 1) and ζ(R₂ − R₁) both equal ζR₂ (2·14)",
                     "ζ = 0 では ζ(R₂ − 1), ζ(R₂ − R₁) はいずれも ζR₂ に等しい (2·14)"),
    "eq_n_F0": ("at ζ = 0, F(0) = R₁² − 1 = β (2·15)", "ζ = 0 では F(0) = R₁² − 1 = β (2·15)"),
    "eq_n_posdef": ("q and |P| are positive: P is positive definite (2·11)–(2·23)",
                    "q と |P| が正: P は正定 (2·11)–(2·23)"),
    "eq_n_P_zero": ("b/a = 0: P = 0 (no control)", "b/a = 0: P = 0 (制御なし)"),
    "eq_n_kappa2_inf": ("c = 2ζmω = 0 at ζ = 0: κ₂ is unbounded",
                        "ζ = 0 では c = 2ζmω = 0 のため κ₂ は発散する"),
    "eq_n_under": ("underdamped: a complex pair", "不足減衰: 共役複素根"),
    "eq_n_critdamped": ("critically damped: a double real pole", "臨界減衰: 実の重根"),
    "eq_n_over": ("overdamped: two real poles; the slow one from λ₁λ₂ = ω²R₁, without "
                  "cancellation",
                  "過減衰: 相異なる二つの実根。遅い根は λ₁λ₂ = ω²R₁ から桁落ちなく求める"),
    "eq_n_never": ("ζ = 0: the poles never turn real (ζ_q stays below 1/√2, (3·12))",
                   "ζ = 0: 特性根は実根にならない (ζ_q は 1/√2 未満, (3·12))"),
    "eq_n_already": ("ζ ≥ 1: the passive poles are already real", "ζ ≥ 1: 原系の根が既に実根"),
    "eq_n_no_fdq": ("not underdamped ((ζR₂)² ≥ R₁): no damped oscillation",
                    "不足減衰でない ((ζR₂)² ≥ R₁): 減衰振動しない"),
    "eq_n_undamped": ("the same b/a applied to the undamped passive system; ζ_q tends to 1/√2 as "
                      "b/a grows",
                      "同じ b/a を非減衰の原系に適用した場合。b/a を大きくすると ζ_q → 1/√2"),
    "eq_n_limit_zeta0": ("not defined at ζ = 0 (c = 0)", "ζ = 0 では定義されない (c = 0)"),
    "eq_n_D0": ("D = 0 (ζ = 0 and b/a = 0): K and ZΩ/(2Dm) are unbounded; the response is the "
                "limit D → 0",
                "D = 0 (ζ = 0 かつ b/a = 0): K と ZΩ/(2Dm) は発散し、応答は D → 0 の極限で求める"),
    "eq_n_Jcrit": ("critically damped (J = 0): (4·3) is taken in the limit J → 0",
                   "臨界減衰 (J = 0): (4·3) は J → 0 の極限で求める"),
    "eq_n_Jover": ("J = iμ: cos Jt and sin(Jt)/J become cosh μt and sinh(μt)/μ",
                   "J = iμ: cos Jt, sin(Jt)/J は cosh μt, sinh(μt)/μ になる"),
    "eq_n_S": ("S = 0 until the pulse ends (t ≤ τ), then 1 (4·4); (4·3) is printed for an "
               "underdamped loop",
               "S はパルス終了 (t ≤ τ) まで 0、その後 1 (4·4)。(4·3) は不足減衰の場合の式"),
    "eq_n_coef13": ("the coefficient of the first and the third term of (4·3)",
                    "(4·3) の第一項と第三項の係数"),
    "eq_n_coef2": ("the coefficient of the second term of (4·3)", "(4·3) の第二項の係数"),
    # erratum notes: {label}, {printed}, {correct}, {why}
    "eq_erratum_text": ("Erratum {label}: printed {printed}; correct {correct}. {why}",
                        "正誤 {label}: 印刷 {printed}、正しくは {correct}。{why}"),
    # errata (equations.ERRATA): where, and one short reason
    "eq_err_R2_label": ("(2·8), (2·10)", "(2·8), (2·10)"),
    "eq_err_R2_why": ("The radical covers the product: only then is w = 2am²ζω(R₂ − 1) the "
                      "positive root of the (2,2) entry of (2·5), w² + 4ζωam²w − am²(2v + "
                      "4bζ²ω²) = 0; R₃ = ζR₂ of (2·20) agrees.",
                      "根号は積全体にかかる。そのときに限り w = 2am²ζω(R₂ − 1) が (2·5) の (2,2) "
                      "成分 w² + 4ζωam²w − am²(2v + 4bζ²ω²) = 0 の正の根になる。(2·20) の R₃ = "
                      "ζR₂ もこれと一致する。"),
    "eq_err_q_label": ("(2·9), expanded form", "(2·9) の展開形"),
    "eq_err_q_why": ("The same misplaced radical as R₂ in (2·8), (2·10); the short form "
                     "2am²ζω³R₁(R₂ − R₁) is right.",
                     "(2·8), (2·10) の R₂ と同じく根号の範囲の誤り。短い形 2am²ζω³R₁(R₂ − R₁) "
                     "は正しい。"),
    "eq_err_k2_label": ("(3·2), symbol list", "(3·2), 記号表"),
    "eq_err_k2_why": ("The symbol list names k₁ twice; the velocity gain is k₂ of (3·1), (3·2).",
                      "記号表で k₁ が二度現れる。速度のフィードバック係数は (3·1), (3·2) の k₂ "
                      "である。"),
    "eq_err_F_label": ("(2·13)", "(2·13)"),
    "eq_err_F_why": ("|P| = qw − v²; the right-hand side 4ζ²R₁(R₂ − R₁)(R₂ − 1) − (R₁ − 1)² "
                     "follows only with w.",
                     "|P| = qw − v² であり、右辺 4ζ²R₁(R₂ − R₁)(R₂ − 1) − (R₁ − 1)² は w "
                     "のときにのみ得られる。"),
    "eq_err_Aq_label": ("(3·5)", "(3·5)"),
    "eq_err_Aq_why": ("A_q = A − BR⁻¹BᵀP with BᵀP = (v, w)/m: the first row (0, 1) is lost and "
                      "v, w are misread as 0, 1.",
                      "A_q = A − BR⁻¹BᵀP, BᵀP = (v, w)/m。第一行 (0, 1) が欠け、v, w が 0, 1 "
                      "と誤読されている。"),
    "eq_err_zq_label": ("(3·9), last form", "(3·9) 最後の形"),
    "eq_err_zq_why": ("ζ_q² = ζ²R₂²/R₁ = ζ²(R₁ + (R₁ − 1)/(2ζ²R₁)) and (R₁ − 1)/R₁ = 1 − 1/(1 + "
                      "κ₁); (3·12) prints this factor correctly.",
                      "ζ_q² = ζ²R₂²/R₁ = ζ²(R₁ + (R₁ − 1)/(2ζ²R₁)) かつ (R₁ − 1)/R₁ = 1 − 1/(1 + "
                      "κ₁)。(3·12) ではこの因子が正しく印刷されている。"),
    "eq_err_fdq0_label": ("(3·13), last form", "(3·13) 最後の形"),
    "eq_err_fdq0_why": ("(1 + R₁)/2 = (2 + κ₁)/2 = 1 + κ₁/2; the middle form is right.",
                        "(1 + R₁)/2 = (2 + κ₁)/2 = 1 + κ₁/2。中間の形は正しい。"),
    "eq_err_limit_label": ("(3·14)", "(3·14)"),
    "eq_err_limit_why": ("κ₂/ζ_q = (R₂ − 1)√R₁/(ζR₂); the limit 0 is unaffected.",
                         "κ₂/ζ_q = (R₂ − 1)√R₁/(ζR₂)。極限値 0 は変わらない。"),
    "eq_err_X2_label": ("(4·1), 2nd row", "(4·1) 2 行目"),
    "eq_err_X2_why": ("X₂ = sX₁, and the half-sine's transform has s² + (π/τ)².",
                      "X₂ = sX₁ であり、正弦半波の変換は s² + (π/τ)² を含む。"),
    "eq_err_J_label": ("(4·2), J", "(4·2) J"),
    "eq_err_J_why": ("The characteristic polynomial is s² + (2ζω + w/(am²))s + ω² + v/(am²) "
                     "(3·4); the printed second form √(ω²R₁ − (ζωR₂)²) is right.",
                     "特性多項式は s² + (2ζω + w/(am²))s + ω² + v/(am²) (3·4)。印刷の二番目の形 "
                     "√(ω²R₁ − (ζωR₂)²) は正しい。"),
    "eq_err_K_label": ("(4·2), K", "(4·2) K"),
    "eq_err_K_why": ("ω²R₁ = ω_q², not ω_dq² = ω_q²(1 − ζ_q²).",
                     "ω²R₁ は ω_q² であり、ω_dq² = ω_q²(1 − ζ_q²) ではない。"),
    "eq_err_accel_label": ("(4·3), 3rd term", "(4·3) 第 3 項"),
    "eq_err_accel_why": ("Partial fractions of s²/((s² + 2Ds + ω_q²)(s² + Ω²)) give −Ω²/(2D(K² + "
                         "Ω²)) for (s + D)/((s + D)² + J²); only then is ẋ₂(0) = 0, as f(0) = 0 "
                         "and x(0) = 0 require.",
                         "s²/((s² + 2Ds + ω_q²)(s² + Ω²)) の部分分数展開で (s + D)/((s + D)² + "
                         "J²) の係数は −Ω²/(2D(K² + Ω²))。このときに限り、f(0) = 0, x(0) = 0 "
                         "から要求される ẋ₂(0) = 0 が成り立つ。"),
}


#: A class follows the teacher (classroom.py): part of the live view's section.
_LIVE.update({
    "class_title": ("Class", "クラス"),
    "class_start": ("Start a class", "クラスを始める"),
    "class_join_label": ("Class code", "クラスのコード"),
    "class_join": ("Join", "参加"),
    "class_code_label": ("Code", "コード"),
    "class_qr_alt": ("QR code of the class's join link", "クラスの参加用リンクの QR コード"),
    "class_link_label": ("Join at", "参加用リンク:"),
    "class_count_label": ("Following:", "追従中の人数:"),
    "class_explore": ("Let the class explore", "各自で操作させる"),
    "class_gather": ("Bring everyone back", "全員を呼び戻す"),
    "class_end": ("End the class", "クラスを終える"),
    "class_fold": ("Hide the QR code", "QR コードを隠す"),
    "class_unfold": ("Show the QR code", "QR コードを表示"),
    "class_following": ("You follow the teacher: the page shows what the teacher shows.",
                        "先生の画面に追従しています: 先生と同じ状態を表示します。"),
    "class_left": ("You moved a control: you no longer follow the teacher.",
                   "操作したため、先生の画面への追従を止めました。"),
    "class_follow": ("Follow the teacher", "先生の画面に追従する"),
    "class_exploring": ("The teacher lets the class explore: the controls are yours.",
                        "先生が各自での操作を許可しています: 自由に操作できます。"),
    "class_ended": ("The class has ended: the page keeps its last state as an ordinary link.",
                    "クラスは終了しました: 最後の状態を通常のリンクとして残します。"),
    "class_unavailable": ("Class sync is unavailable; the page works on its own.",
                          "クラスの同期は利用できません。このページは単独で動作します。"),
    "class_unknown": ("No class has this code.", "このコードのクラスはありません。"),
    "class_limited": ("Too many attempts with unknown codes: wait 1 minute.",
                      "存在しないコードでの試行が多すぎます: 1 分待ってください。"),
})

#: (prefix, table): every key of a table starts with its prefix and with no other.
_SECTIONS = (("", _LIVE), ("p_", _PAPER), ("eq_", _EQUATIONS))


def _merge(sections) -> dict[str, tuple[str, str]]:
    """The sections as one table; a key outside its section's prefix or repeated raises."""
    prefixes = [prefix for prefix, _ in sections if prefix]
    text: dict[str, tuple[str, str]] = {}
    for prefix, table in sections:
        for key, pair in table.items():
            foreign = [p for p in prefixes if p != prefix and key.startswith(p)]
            if not key.startswith(prefix) or foreign:
                raise ValueError(f"i18n key {key!r} is in the section of prefix {prefix!r}")
            if key in text:
                raise ValueError(f"i18n key {key!r} is defined twice")
            text[key] = pair
    return text


#: Every string of the UI: key → (English, Japanese).
TEXT: dict[str, tuple[str, str]] = _merge(_SECTIONS)


def lang_or_default(lang) -> str:
    """``lang`` if it is a supported language code, else ``"en"``."""
    return lang if lang in LANGS else "en"


def tr(lang: str, key: str, /, **kw) -> str:
    """The string ``key`` in ``lang`` (English when ``lang`` is unknown), formatted."""
    text = TEXT[key][1 if lang == "ja" else 0]
    return text.format(**kw) if kw else text


def strings(lang: str, prefix: str) -> dict[str, str]:
    """The section ``prefix`` of :data:`TEXT` in ``lang``, keyed without the prefix, unformatted.

    ``strings(lang, "p_")["fig"]`` is ``tr(lang, "p_fig")`` before formatting; English
    when ``lang`` is unknown.
    """
    i, n = (1 if lang == "ja" else 0), len(prefix)
    return {key[n:]: pair[i] for key, pair in TEXT.items() if key.startswith(prefix)}
