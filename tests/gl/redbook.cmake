# The Red Book's programs (the OpenGL Programming Guide, 1.1 edition: ../shared/redbook, never
# copied or edited), each run unchanged in glut_osmesa.c against Mesa and against liblightlab-gl
# and compared as the programs above are (images within 1 level, >= 99.9 % exact; the GL error
# left at exit and what the program printed, equal). Arguments: see gl_program() in
# CMakeLists.txt. Each program is drawn as it first appears (no events yet).
#
# Issue 28 is to run every RGBA program. December 2026: 25 of the 63 agree with Mesa, below. The
# other 39 are not registered (a failing program would be a known-red test), each with its
# reason; `scripts/redbook-gaps.sh` lists the missing entry points again from the library.
#
# Calls entry points liblightlab-gl lacks (the program cannot load), 30:
#   aapoly aargb alpha alpha3D anti (glBlendFunc); accanti accpersp dof (glAccum,
#   glClearAccum); bezcurve (glMap1f, glEvalCoord1f); bezmesh texturesurf (glMap2f,
#   glMapGrid2f, glEvalMesh2); clip (glClipPlane); depthcue fog (glFogf, glFogfv, glFogi);
#   drawf (glBitmap, glRasterPos2i); feedback (glFeedbackBuffer, glPassThrough, glRenderMode);
#   font (glBitmap, glPushAttrib/glPopAttrib, glRasterPos2i); image (glDrawPixels,
#   glCopyPixels, glPixelZoom, glRasterPos2i); lines model (glLineStipple); pickdepth
#   picksquare select (selection: glRenderMode, glSelectBuffer, the name stack); polyoff
#   (glPolygonMode, glPolygonOffset); polys (glPolygonStipple); stencil (glClearStencil,
#   glStencilFunc, glStencilOp); texgen (glTexGeni, glTexGenfv, glTexImage1D); texprox
#   (glGetTexLevelParameteriv); texsub (glTexSubImage2D); varray (glInterleavedArrays).
# Colour-index mode (GLUT_INDEX), which Mesa's OSMesa does not run either: aaindex, fogindex.
# Load, but draw differently from Mesa:
#   mipmap: mipmaps are not sampled (level 0 only): 6.5 % of pixels over.
#   checker: GL_NEAREST texels at the quads' texel edges: 0.5 % of pixels over (127 levels).
#   nurbs surface trim: GLU's NURBS surfaces (8–26 % over; to be looked at: GLU's evaluator
#     path or its tessellation through our GL).
#   teapots: 4 pixels 2–3 levels over (99.65 % exact).
# That is 30 + 2 + 6 = 38 programs; with the 25 below, the 63.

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
# tex:
gl_program(checker REDBOOK)
gl_program(mipmap REDBOOK)
gl_program(texsub REDBOOK EVENTS "key s")
gl_program(texprox REDBOOK)
gl_program(texgen REDBOOK EVENTS "key e" "key s")
