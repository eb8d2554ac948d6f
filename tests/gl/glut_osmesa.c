/* A GLUT of the tests' own, over OSMesa, for the Red Book's programs (../shared/redbook, issue 28):
 * the programs run unchanged, their window an OSMesa buffer. The same source links against Mesa
 * and against liblightlab-gl (its gl* and OSMesa* calls resolve in each program's link).
 *
 * glutCreateWindow makes an OSMesa context of the window's size (glutInitWindowSize, else GLUT's
 * 300 x 300) with the buffers glutInitDisplayMode asks for (depth 24, stencil 8, accumulation
 * 16 bits: what the programs ask of GLUT); a double-buffered window is one buffer, glutSwapBuffers
 * a glFinish. glutMainLoop calls the reshape callback (else sets the viewport), the display
 * callback, then runs the events of $LIGHTLAB_GLUT_EVENTS in order, each followed by a display
 * when one was posted, writes the buffer as $LIGHTLAB_GLUT_OUT.png (top row first) and the GL
 * error then unread as $LIGHTLAB_GLUT_OUT.txt (also when a callback calls exit), and exits 0.
 * Events, separated by ';':
 *   key C          the keyboard callback with the character C at the window's centre
 *   mouse B S X Y  the mouse callback, B = left|middle|right, S = down|up, at X Y (y down)
 *   motion X Y     the motion callback (a drag) at X Y
 *   menu V         the attached menu's callback with the entry value V
 *   idle N         the idle callback N times (each followed by a posted display)
 *   shot           writes the buffer as $LIGHTLAB_GLUT_OUT-K.png, K = 0, 1, ...
 * A program that asks for colour-index mode (GLUT_INDEX) exits 3 with a message: Mesa's OSMesa
 * does not run it either. In the Mesa build (GLUT_OSMESA_FREEGLUT), glutInit also runs
 * freeglut's where it is linked, whose solids the programs draw (they exit unless it ran; it
 * opens $DISPLAY). */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stb_image_write.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(GLUT_OSMESA_FREEGLUT)
#include <dlfcn.h>
#endif

#include <GL/glut.h> /* the prototypes and constants the programs see */

typedef void (*DisplayFunc)(void);
typedef void (*ReshapeFunc)(int, int);
typedef void (*KeyboardFunc)(unsigned char, int, int);
typedef void (*MouseFunc)(int, int, int, int);
typedef void (*MotionFunc)(int, int);
typedef void (*MenuFunc)(int);

static struct {
  unsigned mode;
  int width, height;
  OSMesaContext context;
  unsigned char* pixels;
  DisplayFunc display, idle;
  ReshapeFunc reshape;
  KeyboardFunc keyboard;
  MouseFunc mouse;
  MotionFunc motion;
  MenuFunc menus[8];
  int menuCount, currentMenu, attachedMenu;
  int redisplay, shots;
} glut = {0, 300, 300, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, {NULL}, 0, 0, 0, 0, 0};

static int failed;    /* a failure's exit writes no picture */
static int finishing; /* in the exit handler, where exit is undefined */

static void fail(const char* what) {
  fprintf(stderr, "glut_osmesa: %s\n", what);
  failed = 1;
  if (finishing) _Exit(1);
  exit(1);
}

void glutInit(int* argc, char** argv) {
#if defined(GLUT_OSMESA_FREEGLUT)
  /* Linked (--as-needed) only where the program draws freeglut's solids. */
  void (*freeglutInit)(int*, char**) = (void (*)(int*, char**))dlsym(RTLD_NEXT, "glutInit");
  if (freeglutInit != NULL) freeglutInit(argc, argv);
#else
  (void)argc;
  (void)argv;
#endif
}

void glutInitDisplayMode(unsigned int mode) {
  glut.mode = mode;
}

void glutInitWindowSize(int width, int height) {
  if (width <= 0 || height <= 0 || width > 4096 || height > 4096) {
    fail("glutInitWindowSize: a size in [1, 4096] expected");
  }
  glut.width = width;
  glut.height = height;
}

void glutInitWindowPosition(int x, int y) {
  (void)x;
  (void)y;
}

int glutCreateWindow(const char* title) {
  (void)title;
  if (glut.context != NULL) fail("glutCreateWindow: one window only");
  if (glut.mode & GLUT_INDEX) {
    fprintf(stderr, "glut_osmesa: colour-index mode (GLUT_INDEX): OSMesa runs RGBA only\n");
    exit(3);
  }
  glut.context = OSMesaCreateContextExt(OSMESA_RGBA, (glut.mode & GLUT_DEPTH) ? 24 : 0,
                                        (glut.mode & GLUT_STENCIL) ? 8 : 0,
                                        (glut.mode & GLUT_ACCUM) ? 16 : 0, NULL);
  if (glut.context == NULL) fail("OSMesaCreateContextExt failed");
  glut.pixels = calloc((size_t)glut.width * (size_t)glut.height, 4);
  if (glut.pixels == NULL ||
      !OSMesaMakeCurrent(glut.context, glut.pixels, GL_UNSIGNED_BYTE, glut.width, glut.height)) {
    fail("OSMesaMakeCurrent failed");
  }
  return 1;
}

void glutDisplayFunc(DisplayFunc f) {
  glut.display = f;
}
void glutReshapeFunc(ReshapeFunc f) {
  glut.reshape = f;
}
void glutKeyboardFunc(KeyboardFunc f) {
  glut.keyboard = f;
}
void glutMouseFunc(MouseFunc f) {
  glut.mouse = f;
}
void glutMotionFunc(MotionFunc f) {
  glut.motion = f;
}
void glutIdleFunc(DisplayFunc f) {
  glut.idle = f;
}
void glutPostRedisplay(void) {
  glut.redisplay = 1;
}
void glutSwapBuffers(void) {
  glFinish();
}

int glutCreateMenu(MenuFunc f) {
  if (glut.menuCount == (int)(sizeof glut.menus / sizeof glut.menus[0])) fail("too many menus");
  glut.menus[glut.menuCount++] = f;
  glut.currentMenu = glut.menuCount;
  return glut.currentMenu;
}

void glutAddMenuEntry(const char* label, int value) {
  (void)label;
  (void)value;
}

void glutAttachMenu(int button) {
  (void)button;
  glut.attachedMenu = glut.currentMenu;
}

/* Colour-index maps: only reached after GLUT_INDEX, which exits first. */
void glutSetColor(int index, GLfloat r, GLfloat g, GLfloat b) {
  (void)index;
  (void)r;
  (void)g;
  (void)b;
  fail("glutSetColor: colour-index mode is not run");
}

static void writeBuffer(const char* suffix) {
  const char* out = getenv("LIGHTLAB_GLUT_OUT");
  char path[4096];
  glFinish();
  snprintf(path, sizeof path, "%s%s.png", out != NULL && *out ? out : "out", suffix);
  stbi_flip_vertically_on_write(1); /* OSMesa's rows are bottom-up, PNG's top-down */
  if (!stbi_write_png(path, glut.width, glut.height, 4, glut.pixels, glut.width * 4)) {
    fail("cannot write the picture");
  }
}

static void displayIfPosted(void) {
  if (glut.redisplay && glut.display != NULL) {
    glut.redisplay = 0;
    glut.display();
  }
}

static int button(const char* name) {
  if (strcmp(name, "left") == 0) return GLUT_LEFT_BUTTON;
  if (strcmp(name, "middle") == 0) return GLUT_MIDDLE_BUTTON;
  if (strcmp(name, "right") == 0) return GLUT_RIGHT_BUTTON;
  fail("an event's mouse button is left, middle or right");
  return 0;
}

static void runEvent(const char* event) {
  char word[16] = "", a[16] = "", b[16] = "";
  int x = 0, y = 0, n = 0;
  if (sscanf(event, " %15s", word) != 1) return; /* an empty event */
  if (strcmp(word, "key") == 0 && sscanf(event, " key %15s", a) == 1 && glut.keyboard) {
    glut.keyboard((unsigned char)a[0], glut.width / 2, glut.height / 2);
  } else if (strcmp(word, "mouse") == 0 &&
             sscanf(event, " mouse %15s %15s %d %d", a, b, &x, &y) == 4 && glut.mouse) {
    glut.mouse(button(a), strcmp(b, "down") == 0 ? GLUT_DOWN : GLUT_UP, x, y);
  } else if (strcmp(word, "motion") == 0 && sscanf(event, " motion %d %d", &x, &y) == 2 &&
             glut.motion) {
    glut.motion(x, y);
  } else if (strcmp(word, "menu") == 0 && sscanf(event, " menu %d", &n) == 1 &&
             glut.attachedMenu > 0) {
    glut.menus[glut.attachedMenu - 1](n);
  } else if (strcmp(word, "idle") == 0 && sscanf(event, " idle %d", &n) == 1) {
    for (; n > 0 && glut.idle != NULL; --n) {
      glut.idle();
      displayIfPosted();
    }
  } else if (strcmp(word, "shot") == 0) {
    char suffix[32];
    snprintf(suffix, sizeof suffix, "-%d", glut.shots++);
    writeBuffer(suffix);
  } else {
    fprintf(stderr, "glut_osmesa: the event '%s' is unknown or has no callback\n", event);
    exit(1);
  }
  displayIfPosted();
}

/* The picture and the error log, once: at the end of the events, or when a callback exits
 * (texprox's display calls exit(0)). */
static void finish(void) {
  static int done = 0;
  FILE* log;
  char path[4096];
  const char* out = getenv("LIGHTLAB_GLUT_OUT");
  if (done || failed || glut.context == NULL) return;
  done = finishing = 1;
  writeBuffer("");
  snprintf(path, sizeof path, "%s.txt", out != NULL && *out ? out : "out");
  log = fopen(path, "w");
  if (log == NULL) fail("cannot write the log");
  fprintf(log, "error at exit: 0x%04x\n", (unsigned)glGetError());
  fclose(log);
  finishing = 0;
}

void glutMainLoop(void) {
  const char* events = getenv("LIGHTLAB_GLUT_EVENTS");
  if (glut.context == NULL) fail("glutMainLoop before glutCreateWindow");
  atexit(finish);
  if (glut.reshape != NULL) {
    glut.reshape(glut.width, glut.height);
  } else {
    glViewport(0, 0, glut.width, glut.height);
  }
  if (glut.display != NULL) glut.display();
  glut.redisplay = 0;
  if (events != NULL) {
    char* copy = strdup(events);
    char* save = NULL;
    char* event;
    if (copy == NULL) fail("out of memory");
    for (event = strtok_r(copy, ";", &save); event != NULL; event = strtok_r(NULL, ";", &save)) {
      runEvent(event);
    }
    free(copy);
  }
  finish();
  OSMesaDestroyContext(glut.context);
  free(glut.pixels);
  exit(0);
}
