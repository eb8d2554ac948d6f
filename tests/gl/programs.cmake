# The programs of the proof (programs/<name>.c, run in harness.c) and the examples
# (examples/gl/<name>.c). Arguments: see gl_program() in CMakeLists.txt.
#
# Every image must be within 1 level per channel of Mesa's. MIN_EXACT is relaxed below the
# default 0.999 only with REASON "rounding ties": the program has flat or smoothly shaded regions
# whose exact colour is a tie, 255·c = k + 1/2 (c = 0.5, 0.9, 0.3 = 0.5·0.6, 0.1 = 0.2·0.5 — the
# default global ambient times a 0.5 material —, 1/6 interpolated...). Mesa's float arithmetic
# lands a hair on either side of the tie, so its pixels there round to k or k + 1 by noise; both
# are within half a level of the true value. Each value sits a little below the fraction
# measured on 2026-12-14 (liblightlab-gl of that day), to catch regressions. (Colours equal at
# all of a triangle's vertices are exact since the pipeline interpolates relative to the first
# vertex, as llvmpipe does; the programs lit that way went back to the default.)

# primitives and vertex attributes
gl_program(prim_points)
gl_program(prim_lines)
gl_program(prim_line_strip)
gl_program(prim_line_loop)
gl_program(prim_triangles MIN_EXACT 0.998 REASON "rounding ties")
gl_program(prim_triangle_strip)
gl_program(prim_triangle_fan)
gl_program(prim_quads MIN_EXACT 0.99 REASON "rounding ties")
gl_program(prim_quad_strip)
gl_program(prim_quad_strip_folded)
gl_program(prim_polygon)
gl_program(rect)
gl_program(vertex_forms)
gl_program(color_forms)
gl_program(normal_forms)
gl_program(shade_model MIN_EXACT 0.997 REASON "rounding ties")

# lighting
gl_program(light_ambient)
gl_program(light_lambert)
gl_program(light_attenuation)
gl_program(light_specular)
gl_program(light_spot)
gl_program(light_eight)
gl_program(light_model_local_viewer)
gl_program(light_model_two_side)
gl_program(light_model_color_control)
gl_program(light_model_forms)
gl_program(light_int_forms)
gl_program(light_eye_space)
gl_program(light_defaults)
gl_program(material_forms)
gl_program(material_defaults)
gl_program(color_material)
gl_program(normalize)
gl_program(rescale_normal)

# raster state, transforms, buffers
gl_program(depth_func)
gl_program(cull_face)
gl_program(matrix_stack)
gl_program(projection)
gl_program(viewport)
gl_program(clear)
gl_program(read_pixels)
gl_program(glu_camera)

# arrays, lists, textures
gl_program(vertex_arrays)
gl_program(draw_elements)
gl_program(display_lists)
gl_program(call_lists)
gl_program(textures)

# queries and errors
gl_program(get_state)
gl_program(get_string)
gl_program(errors_invalid_enum)
gl_program(errors_invalid_value)
gl_program(errors_begin_end)
gl_program(errors_stack)
gl_program(errors_limits)
# texture size limits: GL_MAX_TEXTURE_SIZE, proxies at llvmpipe's 1 GiB, GL_OUT_OF_MEMORY
gl_program(texture_limits)
gl_program(osmesa_api)

# GLUT solids
gl_program(glut_sphere GLUT MIN_EXACT 0.99 REASON "rounding ties")
gl_program(glut_cube GLUT)
gl_program(glut_cone GLUT)
gl_program(glut_torus GLUT MIN_EXACT 0.985 REASON "rounding ties")
gl_program(glut_teapot GLUT MIN_EXACT 0.99 REASON "rounding ties")
gl_program(glut_tetrahedron GLUT)
gl_program(glut_octahedron GLUT MIN_EXACT 0.985 REASON "rounding ties")
gl_program(glut_dodecahedron GLUT MIN_EXACT 0.98 REASON "rounding ties")
gl_program(glut_icosahedron GLUT MIN_EXACT 0.98 REASON "rounding ties")
gl_program(glut_wire GLUT MIN_EXACT 0.975 REASON
           "lit lines: 369 of the 18432 pixels (2 %), all on lines, one level apart: to be matched")

# examples/gl: the lecture's code slide by slide, the teapots, the spot lights
gl_program(lecture_01_triangle_normals EXAMPLE)
gl_program(lecture_02_shared_normal EXAMPLE)
gl_program(lecture_03_materials EXAMPLE GLUT)
gl_program(lecture_04_color_material EXAMPLE GLUT)
gl_program(lecture_05_default_material EXAMPLE GLUT)
gl_program(lecture_06_directional_light EXAMPLE GLUT)
gl_program(lecture_07_point_light EXAMPLE GLUT)
gl_program(lecture_08_spot_light EXAMPLE GLUT)
gl_program(lecture_09_light_model EXAMPLE GLUT)
gl_program(lecture_10_separate_specular EXAMPLE)
gl_program(lecture_11_two_side EXAMPLE MIN_EXACT 0.95 REASON "rounding ties")
gl_program(lecture_12_shininess EXAMPLE GLUT)
gl_program(lecture_13_shading_models EXAMPLE GLUT)
gl_program(teapots EXAMPLE GLUT MIN_EXACT 0.994 MAX_OVER 19 REASON "rounding ties; and the teapot's degenerate patch points (lid-knob apex, spout tip): lightlab-gl's normals there differ from freeglut's, 19 of 98304 pixels up to 5 levels (open: issue 6 note)")
gl_program(spotlight EXAMPLE GLUT)

# fog: random glFog state over every shading, lines and points (programs/fog.c)
gl_program(fog)
# pixels: the raster position, glBitmap, glDrawPixels, glCopyPixels, glReadPixels, the pixel
# store, zoom and transfer, the accumulation buffer
gl_program(raster_pos)
gl_program(raster_clip_planes)
gl_program(bitmap)
gl_program(draw_pixels)
gl_program(copy_pixels)
gl_program(read_formats)
gl_program(accum)
gl_program(accum_none)
gl_program(tex_unpack)
# frag: the per-fragment operations on random state (blending, alpha test, logical operation,
# stencil), each against Mesa's 8-bit arithmetic.
gl_program(blend_random)
gl_program(alpha_logic)
gl_program(stencil_random)
# evaluators (issue 28)
gl_program(eval_random MAX_OVER 1 REASON "one pixel whose centre lies 0.001 px from a random triangle's edge (subpixel snapping); the evaluated vertices equal Mesa's bit for bit (gl_test GlEval.EvaluatesAsMesaDoesToTheBit)")
gl_program(clip_random MAX_OVER 1 REASON "one pixel where a clipped quad strip folds over itself at the cut: the cut vertices are Mesa's geometry, not its float bits (Mesa clips the view volume before the user planes, through its own inverse of the projection)")
# select: selection and feedback (GL 1.1 §5.2, §5.3)
gl_program(select_feedback)
gl_program(select_errors)
# selection and feedback of unfilled polygons: the draw module's clip, then unfilled stage
gl_program(select_unfilled)
# tex: texture sampling on random state (filters x wraps x borders x formats x environments),
# and mipmaps in perspective with every minification filter.
gl_program(texture_states)
gl_program(texture_mipmaps)
gl_program(texture_queries)
gl_program(texture_images)
gl_program(texture_texgen)
# attrib: glPushAttrib/glPopAttrib and the client stack on random state, every group queried
# and drawn (issue 28)
gl_program(attrib_random)

# lines: line and point state, widths, sizes, stipple and smoothing against Mesa (issue 28).
gl_program(lines_state)
gl_program(lines_random)
gl_program(points_random)
gl_program(smooth_random MIN_EXACT 0.998 MAX_OVER 10 REASON "coverage from the pixel centre's distances, where llvmpipe interpolates the aaline/aapoint quad's attribute over two triangles: 17 pixels within 7 levels")

# query: every glGet pname, capability and object query of GL 1.1 against Mesa, in the initial
# state and after random state changes (programs/get_all.c, state_dump.h)
gl_program(get_all)
# query: GL 1.1 §5.4 — every kind of state-changing command compiled, the immediate ones run at
# once, the whole state compared with Mesa after compile, call and compile-and-execute
gl_program(list_commands)
# query: the small entry points' errors and values against Mesa (buffers, indices, edge flags,
# glDrawRangeElements, transpose matrices, GL 1.3's unit, the imaging subset, Begin/End)
gl_program(small_entry)
# query: OSMesa's GL_UNSIGNED_SHORT and GL_FLOAT colour buffers (rendered at 8 bits here, at 16
# bits and in floats by Mesa), OSMESA_COLOR_INDEX, OSMesaGetIntegerv/OSMesaPixelStore's answers
gl_program(osmesa_types MIN_EXACT 0.35 REASON "Mesa renders GL_UNSIGNED_SHORT and GL_FLOAT buffers at 16 bits and in floats, liblightlab-gl at 8 bits widened (k*257, k/255): every channel within one 8-bit level, the rounding of Mesa's wider values to 8 bits differs from the 8-bit pipeline's at about 60 % of the pixels")
# query: the GLUT wire teapot, freeglut 3.4's strips
gl_program(glut_wire_teapot GLUT MIN_EXACT 0.965 REASON
           "lit lines, as glut_wire: 277 of the 9216 pixels (3 %), all on lines, one level apart; none over")


# poly: glPolygonMode, glPolygonOffset, glPolygonStipple and edge flags on random state.
gl_program(polygon_random MAX_OVER 24 REASON
           "18 pixels in 4 of 64 cells (measured), Mesa's draw module departing from GL 2.1, the spec kept (docs/gl.md): 15 from its polygon offset decided by a batch's first triangle's mode (offset_first_tri) rather than each polygon's, 2 from its polygon stipple applied to the unfilled faces' points in a batch with a filled triangle, 1 with the offsets not pinned further")

# texpix: texture borders, glGetTexImage, pixel maps, stencil pixels, the pixel commands'
# selection and feedback, fogged and textured pixel fragments, sized internal formats.
gl_program(texture_borders)
gl_program(get_tex_image)
gl_program(stencil_pixels)
gl_program(pixel_feedback)
gl_program(pixel_fog_texture)
gl_program(pixel_maps)
gl_program(texture_formats MIN_EXACT 0.988 REASON "GL_RGB10 and GL_RGB10_A2 kept at 8 bits (llvmpipe: 10), and GL_RGB5_A1 and GL_R3_G3_B2 filtered 1 level off on some pixels (cause not found): 98.9 % exact, no pixel over 1 level; the texels read back equal")
