import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.*;
import java.lang.management.*;
import java.util.Arrays;
/**
 * The pyramid of {@code spacetow bench scene pyramid} in JBox2D 2.2.1.1: 20 rows of 1 × 1 boxes,
 * 1.125 apart, on a static ground, friction 0.3, restitution 0, gravity (0, -10), 1/60 s steps
 * with 8 velocity and 3 position iterations, 600 steps. Prints the median of 5 timed runs after 3
 * warm-up runs, in CPU microseconds per step, with sleeping as given (true is JBox2D's default:
 * resting bodies stop being simulated, work this benchmark's CRAPPY scene always does).
 */
public class JBox2dPyramid {
  static World build(boolean sleep) {
    World w = new World(new Vec2(0, -10));
    w.setAllowSleep(sleep);
    BodyDef gd = new BodyDef(); gd.position.set(0, -0.5f);
    Body g = w.createBody(gd); PolygonShape gs = new PolygonShape(); gs.setAsBox(40, 0.5f); g.createFixture(gs, 0);
    PolygonShape box = new PolygonShape(); box.setAsBox(0.5f, 0.5f);
    for (int row = 0; row < 20; row++) { int count = 20 - row;
      for (int i = 0; i < count; i++) { BodyDef bd = new BodyDef(); bd.type = BodyType.DYNAMIC;
        bd.position.set((float)((i - 0.5 * (count - 1)) * 1.125), (float)(0.5 + row)); Body b = w.createBody(bd);
        FixtureDef fd = new FixtureDef(); fd.shape = box; fd.density = 1; fd.friction = 0.3f; fd.restitution = 0; b.createFixture(fd); } }
    return w;
  }
  public static void main(String[] a) {
    boolean sleep = Boolean.parseBoolean(a[0]);
    ThreadMXBean t = ManagementFactory.getThreadMXBean();
    for (int warm = 0; warm < 3; warm++) { World w = build(sleep); for (int i = 0; i < 600; i++) w.step(1f/60, 8, 3); }
    long[] ns = new long[5];
    for (int r = 0; r < 5; r++) { World w = build(sleep); long s = t.getCurrentThreadCpuTime(); for (int i = 0; i < 600; i++) w.step(1f/60, 8, 3); ns[r] = t.getCurrentThreadCpuTime() - s; }
    Arrays.sort(ns);
    System.out.printf("jbox2d pyramid sleep=%s us_per_update=%.1f (min %.1f max %.1f)%n", sleep, ns[2]/1e3/600, ns[0]/1e3/600, ns[4]/1e3/600);
  }
}
