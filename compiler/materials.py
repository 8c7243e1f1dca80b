"""Library materials, finishes, colours and render presets, as data.

The values are POV-Ray 3.7's own (colors.inc, metals.inc, textures.inc, stars.inc,
rad_def.inc), so the POV-Ray backend can `#include` a library item and name it while
the mesh backends read its colour, reflectivity and metalness from the same table.
"""
from __future__ import annotations

# colors.inc: name -> rgb
COLORS = {
    "Red": (1.0, 0.0, 0.0),
    "Green": (0.0, 1.0, 0.0),
    "Blue": (0.0, 0.0, 1.0),
    "Yellow": (1.0, 1.0, 0.0),
    "Cyan": (0.0, 1.0, 1.0),
    "Magenta": (1.0, 0.0, 1.0),
    "White": (1.0, 1.0, 1.0),
    "Black": (0.0, 0.0, 0.0),
    "Gray05": (0.05, 0.05, 0.05),
    "Gray10": (0.1, 0.1, 0.1),
    "Gray15": (0.15, 0.15, 0.15),
    "Gray20": (0.2, 0.2, 0.2),
    "Gray25": (0.25, 0.25, 0.25),
    "Gray30": (0.3, 0.3, 0.3),
    "Gray35": (0.35, 0.35, 0.35),
    "Gray40": (0.4, 0.4, 0.4),
    "Gray45": (0.45, 0.45, 0.45),
    "Gray50": (0.5, 0.5, 0.5),
    "Gray55": (0.55, 0.55, 0.55),
    "Gray60": (0.6, 0.6, 0.6),
    "Gray65": (0.65, 0.65, 0.65),
    "Gray70": (0.7, 0.7, 0.7),
    "Gray75": (0.75, 0.75, 0.75),
    "Gray80": (0.8, 0.8, 0.8),
    "Gray85": (0.85, 0.85, 0.85),
    "Gray90": (0.9, 0.9, 0.9),
    "Gray95": (0.95, 0.95, 0.95),
    "DimGray": (0.329412, 0.329412, 0.329412),
    "DimGrey": (0.329412, 0.329412, 0.329412),
    "Gray": (0.752941, 0.752941, 0.752941),
    "Grey": (0.752941, 0.752941, 0.752941),
    "LightGray": (0.658824, 0.658824, 0.658824),
    "LightGrey": (0.658824, 0.658824, 0.658824),
    "VLightGray": (0.8, 0.8, 0.8),
    "VLightGrey": (0.8, 0.8, 0.8),
    "Aquamarine": (0.439216, 0.858824, 0.576471),
    "BlueViolet": (0.62352, 0.372549, 0.623529),
    "Brown": (0.647059, 0.164706, 0.164706),
    "CadetBlue": (0.372549, 0.623529, 0.623529),
    "Coral": (1.0, 0.498039, 0.0),
    "CornflowerBlue": (0.258824, 0.258824, 0.435294),
    "DarkGreen": (0.184314, 0.309804, 0.184314),
    "DarkOliveGreen": (0.309804, 0.309804, 0.184314),
    "DarkOrchid": (0.6, 0.196078, 0.8),
    "DarkSlateBlue": (0.119608, 0.137255, 0.556863),
    "DarkSlateGray": (0.184314, 0.309804, 0.309804),
    "DarkSlateGrey": (0.184314, 0.309804, 0.309804),
    "DarkTurquoise": (0.439216, 0.576471, 0.858824),
    "Firebrick": (0.556863, 0.137255, 0.137255),
    "ForestGreen": (0.137255, 0.556863, 0.137255),
    "Gold": (0.8, 0.498039, 0.196078),
    "Goldenrod": (0.858824, 0.858824, 0.439216),
    "GreenYellow": (0.576471, 0.858824, 0.439216),
    "IndianRed": (0.309804, 0.184314, 0.184314),
    "Khaki": (0.623529, 0.623529, 0.372549),
    "LightBlue": (0.74902, 0.847059, 0.847059),
    "LightSteelBlue": (0.560784, 0.560784, 0.737255),
    "LimeGreen": (0.196078, 0.8, 0.196078),
    "Maroon": (0.556863, 0.137255, 0.419608),
    "MediumAquamarine": (0.196078, 0.8, 0.6),
    "MediumBlue": (0.196078, 0.196078, 0.8),
    "MediumForestGreen": (0.419608, 0.556863, 0.137255),
    "MediumGoldenrod": (0.917647, 0.917647, 0.678431),
    "MediumOrchid": (0.576471, 0.439216, 0.858824),
    "MediumSeaGreen": (0.258824, 0.435294, 0.258824),
    "MediumTurquoise": (0.439216, 0.858824, 0.858824),
    "MediumVioletRed": (0.858824, 0.439216, 0.576471),
    "MidnightBlue": (0.184314, 0.184314, 0.309804),
    "Navy": (0.137255, 0.137255, 0.556863),
    "NavyBlue": (0.137255, 0.137255, 0.556863),
    "Orange": (1.0, 0.5, 0.0),
    "Orchid": (0.858824, 0.439216, 0.858824),
    "PaleGreen": (0.560784, 0.737255, 0.560784),
    "Pink": (0.737255, 0.560784, 0.560784),
    "Plum": (0.917647, 0.678431, 0.917647),
    "Salmon": (0.435294, 0.258824, 0.258824),
    "SeaGreen": (0.137255, 0.556863, 0.419608),
    "Sienna": (0.556863, 0.419608, 0.137255),
    "SkyBlue": (0.196078, 0.6, 0.8),
    "SteelBlue": (0.137255, 0.419608, 0.556863),
    "Tan": (0.858824, 0.576471, 0.439216),
    "Thistle": (0.847059, 0.74902, 0.847059),
    "Turquoise": (0.678431, 0.917647, 0.917647),
    "Violet": (0.309804, 0.184314, 0.309804),
    "VioletRed": (0.8, 0.196078, 0.6),
    "Wheat": (0.847059, 0.847059, 0.74902),
    "YellowGreen": (0.6, 0.8, 0.196078),
    "SummerSky": (0.22, 0.69, 0.87),
    "RichBlue": (0.35, 0.35, 0.67),
    "Brass": (0.71, 0.65, 0.26),
    "Copper": (0.72, 0.45, 0.2),
    "Bronze": (0.55, 0.47, 0.14),
    "Bronze2": (0.65, 0.49, 0.24),
    "Silver": (0.9, 0.91, 0.98),
    "BrightGold": (0.85, 0.85, 0.1),
    "OldGold": (0.81, 0.71, 0.23),
    "Feldspar": (0.82, 0.57, 0.46),
    "Quartz": (0.85, 0.85, 0.95),
    "NeonPink": (1.0, 0.43, 0.78),
    "DarkPurple": (0.53, 0.12, 0.47),
    "NeonBlue": (0.3, 0.3, 1.0),
    "CoolCopper": (0.85, 0.53, 0.1),
    "MandarinOrange": (0.89, 0.47, 0.2),
    "LightWood": (0.91, 0.76, 0.65),
    "MediumWood": (0.65, 0.5, 0.39),
    "DarkWood": (0.52, 0.37, 0.26),
    "SpicyPink": (1.0, 0.11, 0.68),
    "SemiSweetChoc": (0.42, 0.26, 0.15),
    "BakersChoc": (0.36, 0.2, 0.09),
    "Flesh": (0.96, 0.8, 0.69),
    "NewTan": (0.92, 0.78, 0.62),
    "NewMidnightBlue": (0.0, 0.0, 0.61),
    "VeryDarkBrown": (0.35, 0.16, 0.14),
    "DarkBrown": (0.36, 0.25, 0.2),
    "DarkTan": (0.59, 0.41, 0.31),
    "GreenCopper": (0.32, 0.49, 0.46),
    "DkGreenCopper": (0.29, 0.46, 0.43),
    "DustyRose": (0.52, 0.39, 0.39),
    "HuntersGreen": (0.13, 0.37, 0.31),
    "Scarlet": (0.55, 0.09, 0.09),
    "Med_Purple": (0.73, 0.16, 0.96),
    "Light_Purple": (0.87, 0.58, 0.98),
    "Very_Light_Purple": (0.94, 0.81, 0.99),
    "MediumSlateBlue": (0.498039, 0.0, 1.0),
    "MediumSpringGreen": (0.498039, 1.0, 0.0),
    "OrangeRed": (1.0, 0.25, 0.0),
    "SlateBlue": (0.0, 0.498039, 1.0),
    "SpringGreen": (0.0, 1.0, 0.498039),
    "Mica": (0.0, 0.0, 0.0),
}

COLORS_INCLUDE = "colors.inc"

# metals.inc pigments: name -> rgb
METAL_PIGMENTS = {
    "P_Brass1": (0.30, 0.20, 0.10), "P_Brass2": (0.50, 0.35, 0.25),
    "P_Brass3": (0.58, 0.42, 0.20), "P_Brass4": (0.65, 0.50, 0.25),
    "P_Brass5": (0.70, 0.55, 0.40),
    "P_Copper1": (0.40, 0.20, 0.15), "P_Copper2": (0.50, 0.25, 0.15),
    "P_Copper3": (0.60, 0.30, 0.15), "P_Copper4": (0.70, 0.25, 0.15),
    "P_Copper5": (0.65, 0.35, 0.15),
    "P_Chrome1": (0.20, 0.20, 0.20), "P_Chrome2": (0.39, 0.41, 0.43),
    "P_Chrome3": (0.50, 0.50, 0.50), "P_Chrome4": (0.75, 0.75, 0.75),
    "P_Chrome5": (0.95, 0.95, 0.95),
    "P_Silver1": (0.94, 0.93, 0.80), "P_Silver2": (0.94, 0.93, 0.85),
    "P_Silver3": (0.94, 0.93, 0.90), "P_Silver4": (0.95, 0.91, 0.91),
    "P_Silver5": (0.91, 0.95, 0.91),
}

# metals.inc finishes: name -> finish values
# POV-Ray 3.7's default finish: what a material without a finish gets (the SDL backend
# writes it out where a scene-wide #default finish is active; PBR reads it).
POV_DEFAULT_FINISH = dict(ambient=0.1, diffuse=0.6, brilliance=1.0, specular=0.0,
                          roughness=0.05, reflection=0.0, metallic=False, phong=0.0)

METAL_FINISHES = {
    "F_MetalA": dict(ambient=0.35, brilliance=2, diffuse=0.3, metallic=True, specular=0.80,
                     roughness=1 / 20, reflection=0.1),
    "F_MetalB": dict(ambient=0.30, brilliance=3, diffuse=0.4, metallic=True, specular=0.70,
                     roughness=1 / 60, reflection=0.25),
    "F_MetalC": dict(ambient=0.25, brilliance=4, diffuse=0.5, metallic=True, specular=0.80,
                     roughness=1 / 80, reflection=0.5),
    "F_MetalD": dict(ambient=0.15, brilliance=5, diffuse=0.6, metallic=True, specular=0.80,
                     roughness=1 / 100, reflection=0.65),
    "F_MetalE": dict(ambient=0.1, brilliance=6, diffuse=0.7, metallic=True, specular=0.80,
                     roughness=1 / 120, reflection=0.8),
}

FINISH_INCLUDE = {name: "metals.inc" for name in METAL_FINISHES}


def _metal_textures():
    out = {}
    for metal, count in (("Brass", 5), ("Copper", 5), ("Chrome", 5), ("Silver", 5)):
        for i in range(1, count + 1):
            for letter in "ABCDE":
                out[f"T_{metal}_{i}{letter}"] = dict(
                    color=METAL_PIGMENTS[f"P_{metal}{i}"], finish=f"F_Metal{letter}",
                    include="metals.inc")
    return out


# Library textures: name -> solid colour or pattern, a finish (a library name or values),
# the include file that declares it, and whether it is self-lit (ambient 1, diffuse 0).
TEXTURES = {
    **_metal_textures(),
    "Chrome_Metal": dict(color=(0.658824, 0.658824, 0.658824),
                         finish=dict(ambient=0.3, diffuse=0.7, reflection=0.15,
                                     brilliance=8, specular=0.8, roughness=0.1),
                         include="textures.inc"),
    "Starfield1": dict(pattern="granite", turbulence=1.0,
                       color_map=[(0.000, (0, 0, 0)), (0.270, (0, 0, 0)),
                                  (0.270, (0.5, 0.5, 0.4)), (0.280, (0.8, 0.8, 0.4)),
                                  (0.280, (0, 0, 0)), (0.470, (0, 0, 0)),
                                  (0.470, (0.4, 0.4, 0.5)), (0.480, (0.4, 0.4, 0.8)),
                                  (0.480, (0, 0, 0)), (0.680, (0, 0, 0)),
                                  (0.680, (0.5, 0.4, 0.4)), (0.690, (0.8, 0.4, 0.4)),
                                  (0.690, (0, 0, 0)), (0.880, (0, 0, 0)),
                                  (0.880, (0.5, 0.5, 0.5)), (0.890, (1, 1, 1)),
                                  (0.890, (0, 0, 0)), (1.000, (0, 0, 0))],
                       # the mean colour over the pattern, for backends without patterns
                       color=(0.012, 0.012, 0.011),
                       finish=dict(diffuse=0.0, ambient=1.0), self_lit=True,
                       include="stars.inc"),
}

# rad_def.inc's Rad_Settings presets (adc_bailout written out as a number).
RADIOSITY_PRESETS = {
    "Radiosity_Default": {},
    "Radiosity_Debug": dict(pretrace_start=0.08, pretrace_end=0.02, count=10, nearest_count=1,
                            error_bound=0.3, recursion_limit=1, low_error_factor=0.8,
                            gray_threshold=0, minimum_reuse=0.015, brightness=1.0,
                            adc_bailout=0.005),
    "Radiosity_Fast": dict(pretrace_start=0.08, pretrace_end=0.02, count=80, nearest_count=5,
                           error_bound=0.4, recursion_limit=1, low_error_factor=0.9,
                           gray_threshold=0, minimum_reuse=0.025, brightness=1.0,
                           adc_bailout=0.005),
    "Radiosity_Normal": dict(pretrace_start=0.08, pretrace_end=0.01, count=200, nearest_count=7,
                             error_bound=0.3, recursion_limit=1, low_error_factor=0.75,
                             gray_threshold=0, minimum_reuse=0.017, brightness=1.0,
                             adc_bailout=0.005),
    "Radiosity_2Bounce": dict(pretrace_start=0.08, pretrace_end=0.01, count=200,
                              nearest_count=7, error_bound=0.3, recursion_limit=2,
                              low_error_factor=0.75, gray_threshold=0, minimum_reuse=0.017,
                              brightness=1.0, adc_bailout=0.005),
    "Radiosity_Final": dict(pretrace_start=0.08, pretrace_end=0.004, count=800, nearest_count=9,
                            error_bound=0.2, recursion_limit=1, low_error_factor=0.7,
                            gray_threshold=0, minimum_reuse=0.01, brightness=1.0,
                            adc_bailout=0.005),
}

RADIOSITY_KEYS = ("pretrace_start", "pretrace_end", "count", "nearest_count", "error_bound",
                  "recursion_limit", "low_error_factor", "gray_threshold", "minimum_reuse",
                  "brightness", "adc_bailout")

NORMAL_PATTERNS = ("bumps", "dents", "wrinkles", "ripples", "waves")
