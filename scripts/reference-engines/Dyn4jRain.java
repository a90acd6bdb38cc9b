import org.dyn4j.dynamics.Body;
import org.dyn4j.geometry.*;
import org.dyn4j.world.World;
import java.lang.management.*;
import java.util.Arrays;
/**
 * The rain of {@code spacetow bench scene rain} in dyn4j 5.0.2: 1000 circles of radius 0.5 from a
 * 25 × 40 grid (pitch 1.5, odd rows shifted half a pitch) into a static box 40 wide, friction 0.3,
 * restitution 0, gravity (0, -10), 1/60 s steps at dyn4j's default solver iterations, 600 steps.
 * Prints the median of 5 timed runs after 2 warm-up runs, in CPU microseconds per step, with
 * at-rest detection as given (true is dyn4j's default).
 */
public class Dyn4jRain {
  static World<Body> build(boolean rest) {
    World<Body> w = new World<>();
    w.setGravity(0, -10);
    w.getSettings().setAtRestDetectionEnabled(rest);
    w.getSettings().setStepFrequency(1.0 / 60.0);
    addStatic(w, Geometry.createRectangle(42, 1), 0, -0.5);
    addStatic(w, Geometry.createRectangle(1, 80), -20.5, 40);
    addStatic(w, Geometry.createRectangle(1, 80), 20.5, 40);
    for (int row = 0; row < 40; row++) { double shift = row % 2 == 0 ? 0 : 0.75;
      for (int c = 0; c < 25; c++) { Body b = new Body(); b.addFixture(Geometry.createCircle(0.5), 1.0, 0.3, 0.0);
        b.setMass(MassType.NORMAL); b.translate(-0.5 * 24 * 1.5 + c * 1.5 + shift - 0.375, 2.0 + row * 1.5); w.addBody(b); } }
    return w;
  }
  static void addStatic(World<Body> w, Convex s, double x, double y) { Body b = new Body(); b.addFixture(s, 1.0, 0.3, 0.0); b.setMass(MassType.INFINITE); b.translate(x, y); w.addBody(b); }
  public static void main(String[] a) {
    boolean rest = Boolean.parseBoolean(a[0]);
    ThreadMXBean t = ManagementFactory.getThreadMXBean();
    for (int warm = 0; warm < 2; warm++) { World<Body> w = build(rest); for (int i = 0; i < 600; i++) w.step(1); }
    long[] ns = new long[5];
    for (int r = 0; r < 5; r++) { World<Body> w = build(rest); long s = t.getCurrentThreadCpuTime(); for (int i = 0; i < 600; i++) w.step(1); ns[r] = t.getCurrentThreadCpuTime() - s; }
    Arrays.sort(ns);
    System.out.printf("dyn4j rain atRest=%s us_per_update=%.1f (min %.1f max %.1f)%n", rest, ns[2]/1e3/600, ns[0]/1e3/600, ns[4]/1e3/600);
  }
}
