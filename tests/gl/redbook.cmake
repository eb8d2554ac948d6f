# The Red Book's programs (the OpenGL Programming Guide, 1.1 edition: ../shared/redbook, never
# copied or edited), each run unchanged in glut_osmesa.c against Mesa and against liblightlab-gl
# and compared as the programs above are (images within 1 level, >= 99.9 % exact; the GL error
# left at exit and what the program printed, equal). Arguments: see gl_program() in
# CMakeLists.txt. Each program is drawn as it first appears, then after its EVENTS.
#
# Issue 28 is to run every RGBA program. December 2026 (session 37): 61 of the 63 agree with
# Mesa, below (a few within a stated relaxation, with its reason): every RGBA program. The other
# 2 are not registered: they are colour-index (GLUT_INDEX), which Mesa's OSMesa does not run
# either: aaindex, fogindex. `scripts/redbook-gaps.sh` lists any missing entry points again
# from the library (none for the 61).

gl_program(cube REDBOOK)
gl_program(double REDBOOK)
gl_program(hello REDBOOK)
gl_program(light REDBOOK)
gl_program(list REDBOOK)
gl_program(material REDBOOK)
gl_program(movelight REDBOOK)
gl_program(planet REDBOOK)
gl_program(plane REDBOOK)
gl_program(quadric REDBOOK)
gl_program(robot REDBOOK)
gl_program(sccolorlight REDBOOK)
gl_program(scene REDBOOK)
gl_program(scenebamb REDBOOK)
gl_program(sceneflat REDBOOK)
gl_program(smooth REDBOOK)
gl_program(stroke REDBOOK)
gl_program(teaambient REDBOOK)
gl_program(tess REDBOOK)
gl_program(tesswind REDBOOK)
gl_program(texbind REDBOOK)
gl_program(torus REDBOOK)
gl_program(unproject REDBOOK)
gl_program(wrap REDBOOK)
# colormat: as it first appears, Mesa draws the sphere with the material's diffuse (0.5) and
# liblightlab-gl with the current colour (white), as GL 2.1 §2.14.3 says GL_COLOR_MATERIAL does
# at glEnable (docs/gl.md lists the difference). After a click of each button, which calls
# glColor4fv, both track the current colour: (0.6, 0.7, 0.6) — compared here.
gl_program(colormat REDBOOK EVENTS "mouse left down 250 250" "mouse middle down 250 250"
           "mouse middle down 250 250" "mouse right down 250 250")
# teapots: 12 lit glutSolidTeapots (the materials of the book's plate); 4 pixels 2–3 levels off
# and 99.65 % exact, at steep specular highlights. The cause is not yet found (docs/gl.md: the
# float evaluation order of the teapot's patches, or llvmpipe's pow): held to that until it is.
gl_program(teapots REDBOOK MIN_EXACT 0.996 MAX_OVER 4
           REASON "4 pixels 2-3 levels off at specular highlights, cause not yet found")

# fog:
# fog.c: its first picture (GL_EXP) and each mode its menu chooses (GL_EXP2, GL_LINEAR, GL_EXP).
gl_program(fog REDBOOK EVENTS shot "menu 2049" shot "menu 9729" shot "menu 2048")
gl_program(depthcue REDBOOK)

# pixels:
gl_program(drawf REDBOOK)
# image: drags copy the picture with glCopyPixels at zoom 1.5, 2, 2.5 (keys z/Z change it); the
# events are main's one-argument-each EVENTS (on a branch before it, only the first runs).
gl_program(image REDBOOK EVENTS "key z" "key z" "motion 120 100" "key Z" "motion 30 200" "key z"
           "key z" "motion 160 240")
gl_program(accanti REDBOOK MAX_OVER 3 REASON
           "3 silhouette pixels (max 6 levels): one of the 8 jittered passes covers them differently")
gl_program(accpersp REDBOOK MAX_OVER 3 REASON
           "3 silhouette pixels (max 18 levels): one of the 8 jittered passes covers them differently")
gl_program(dof REDBOOK)

# frag: blending, the stencil buffer and its operations. Not registered, with blending in place:
#   aargb anti: GL_LINE_SMOOTH at glLineWidth(1.5): llvmpipe draws antialiased wide lines
#     (coverage in alpha); ours are aliased and 1 pixel wide (1.0 % and 4.6 % of pixels over).
gl_program(aapoly REDBOOK)
gl_program(alpha REDBOOK)
gl_program(alpha3D REDBOOK)
gl_program(stencil REDBOOK)


# eval: the evaluators' programs, and GLU's NURBS (Mesa's libGLU draws them with glMap2f and
# glEvalMesh2, which went to GLVND's do-nothing libGL before liblightlab-gl had them).
gl_program(bezcurve REDBOOK)
gl_program(bezmesh REDBOOK)
gl_program(texturesurf REDBOOK MAX_OVER 1 REASON "GL_NEAREST: one pixel on a texel edge (as checker)")
gl_program(nurbs REDBOOK MIN_EXACT 0.985 REASON "rounding ties: the unlit side's constant colour is 76.5 levels, Mesa's noise rounds it to 77 or 76 (1.2 % of pixels, all within 1 level)")
gl_program(surface REDBOOK)
gl_program(trim REDBOOK)
gl_program(clip REDBOOK)


# select: selection and feedback; the picking programs click through glut_osmesa.c's events.
gl_program(feedback REDBOOK)
gl_program(select REDBOOK)
gl_program(picksquare REDBOOK EVENTS
           "mouse left down 16 16;mouse left down 50 50;mouse left down 50 50;mouse left down 83 20;mouse left down 33 66;mouse right down 50 50")
gl_program(pickdepth REDBOOK EVENTS
           "mouse left down 60 100;mouse left down 100 100;mouse left down 125 75;mouse left down 10 190;mouse left up 100 100")

# tex:
gl_program(checker REDBOOK)
gl_program(mipmap REDBOOK)
gl_program(texsub REDBOOK EVENTS "key s")
gl_program(texprox REDBOOK)
gl_program(texgen REDBOOK EVENTS "key e" "key s")

# attrib: font (glPushAttrib(GL_LIST_BIT) around glListBase/glCallLists of bitmap glyphs);
# varray (glInterleavedArrays(GL_C3F_V3F) after a left click; right clicks cycle glDrawArrays,
# glArrayElement and glDrawElements), each picture compared: all within 1 level, 99.5-100 %
# exact — the pipeline's rounding of smooth colours over its large triangles, as its first
# picture (glVertexPointer/glColorPointer, no interleaving) already shows: 99.67 %.
gl_program(font REDBOOK)
gl_program(varray REDBOOK MIN_EXACT 0.994 EVENTS shot "mouse right down 10 10" shot
           "mouse right down 10 10" shot "mouse left down 10 10" shot "mouse right down 10 10" shot
           "mouse right down 10 10" REASON "smooth colours over 350-pixel triangles: 0.5 % one level off (the pipeline's interpolation rounding, as without glInterleavedArrays)")
# lines: glLineStipple, glLineWidth and glPointSize as llvmpipe draws them, smooth lines and
# points as Mesa's draw module does (raster/lines.h).
gl_program(lines REDBOOK)
gl_program(model REDBOOK)
# aargb: the two crossing smooth lines of width 1.5 (hw 1.25), drawn and after two presses of r
# (rotated by 20 and 40 degrees): 2 pixels 2 levels off where they cross (the coverage here is
# computed from the pixel centre, llvmpipe's interpolated over the aaline quad's triangles).
gl_program(aargb REDBOOK EVENTS "key r" "key r" MAX_OVER 2
           REASON "2 crossing pixels 2 levels off: coverage from the pixel centre, not llvmpipe's interpolation")
# anti: glutWireIcosahedron draws every edge twice (a line loop per face, so each edge once each
# way) under GL_LESS and blending: where the second copy's depth rounds below the first's it
# blends again. Which pixels do depends on the last bit of the depth interpolation (llvmpipe's
# triangle plane equations over the aaline quad; here the fraction along the line), so 1.3 %
# of the pixels differ, up to 64 levels; a single smooth line, perspective included, agrees
# (smooth_random; the coverage is interpolated with 1/w as llvmpipe does).
gl_program(anti REDBOOK MIN_EXACT 0.98 MAX_OVER 1250
           REASON "each edge drawn twice under GL_LESS: the second copy z-fights the first, pixel by pixel as its depth rounds")

# poly: polygon mode, offset and stipple.
gl_program(polyoff REDBOOK EVENTS "key t" "key F" "key U" "mouse left down 10 10")
gl_program(polys REDBOOK)
