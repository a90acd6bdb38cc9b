/**
 * Rigid bodies, connectors and their integration: {@link crappy.dynamics.Body} (state in primitive
 * fields, so updates allocate nothing), {@link crappy.dynamics.BodyDef} (validated definitions),
 * {@link crappy.dynamics.Connector} (Hooke's law with damping and truncation), the
 * {@link crappy.dynamics.Integrator}s and {@link crappy.dynamics.Dynamics}, the id-ordered registry
 * the world drives. The contact solver lives here too, so it can reach the bodies' package-private
 * velocity and mass members without widening the public API.
 */
package crappy.dynamics;
