// box2d-driver <scene.txt> <on|off> <poses.bin>: one standard scene of `spacetow bench scene`, as
// written by reference.Box2dScene, simulated in Box2D v3 at 1/60 s steps, 4 substeps, one thread,
// with sleeping on or off.
//
// Procedure (as spacetow.bench.SceneBenchmark's): one untimed run that writes every body's pose
// after every step to poses.bin (for the scene's quality probe on the Java side), two more untimed
// runs, then five timed runs, each of a freshly built world; the cost is the median run's CPU time
// of this thread divided by the steps per run. Every run must end on the same poses, bit for bit,
// as the first.
//
// Input, one line per item (numbers in decimal, as Java's Double.toString prints them):
//   scene <name> <updates> <bodies>
//   body <static|dynamic> <x> <y> <angle> <vx> <vy> <w> <friction> <restitution> <mass> <cx> <cy> <inertia>
//        then one of: circle <cx> <cy> <r> | polygon <n> <x1> <y1> ... | segment <x1> <y1> <x2> <y2> <g1x> <g1y> <g2x> <g2y>
// (velocity of the body's origin; mass, centroid and inertia about the centroid in body-local terms,
// set on dynamic bodies; a segment is a one-sided Box2D chain segment with its two ghost vertices).
// poses.bin, little-endian: int32 bodies, int32 updates, bodies doubles of mass, then per step and
// body the origin's x, y and the angle as doubles.
// Prints: box2d scene=<name> sleep=<on|off> us_per_update=<median> asleep_at=<first update after
// which no body is awake, or -1>
#define _POSIX_C_SOURCE 199309L

#include "box2d/box2d.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define WARMUP_RUNS 2
#define TIMED_RUNS 5
#define SUBSTEPS 4
#define STEP ( 1.0f / 60.0f )

typedef struct Body
{
	b2BodyType type;
	float x, y, angle, vx, vy, w, friction, restitution, mass, cx, cy, inertia;
	char kind[16];
	int count;
	float v[2 * B2_MAX_POLYGON_VERTICES];
} Body;

typedef struct Scene
{
	char name[64];
	int updates;
	int count;
	Body* bodies;
} Scene;

static void fail( const char* message, const char* detail )
{
	fprintf( stderr, "box2d-driver: %s%s\n", message, detail );
	exit( 2 );
}

static float number( FILE* in, const char* what )
{
	double value;
	if ( fscanf( in, "%lf", &value ) != 1 )
	{
		fail( "expected a number for ", what );
	}
	return (float)value;
}

static void readShape( FILE* in, Body* b )
{
	if ( fscanf( in, "%15s", b->kind ) != 1 )
	{
		fail( "expected a shape", "" );
	}
	if ( strcmp( b->kind, "circle" ) == 0 )
	{
		b->count = 3;
	}
	else if ( strcmp( b->kind, "polygon" ) == 0 )
	{
		b->count = 2 * (int)number( in, "polygon vertex count" );
		if ( b->count < 6 || b->count > 2 * B2_MAX_POLYGON_VERTICES )
		{
			fail( "polygon vertex count out of range", "" );
		}
	}
	else if ( strcmp( b->kind, "segment" ) == 0 )
	{
		b->count = 8;
	}
	else
	{
		fail( "shape must be circle, polygon or segment but was ", b->kind );
	}
	for ( int k = 0; k < b->count; k++ )
	{
		b->v[k] = number( in, b->kind );
	}
}

static Scene readScene( const char* path )
{
	FILE* in = fopen( path, "r" );
	if ( in == NULL )
	{
		fail( "cannot read ", path );
	}
	Scene s;
	if ( fscanf( in, "scene %63s %d %d", s.name, &s.updates, &s.count ) != 3 )
	{
		fail( "expected 'scene <name> <updates> <bodies>' in ", path );
	}
	s.bodies = calloc( s.count, sizeof( Body ) );
	for ( int i = 0; i < s.count; i++ )
	{
		Body* b = s.bodies + i;
		char type[16];
		if ( fscanf( in, " body %15s", type ) != 1 )
		{
			fail( "expected 'body <type> ...' in ", path );
		}
		b->type = strcmp( type, "dynamic" ) == 0 ? b2_dynamicBody : b2_staticBody;
		float* fields[] = { &b->x, &b->y, &b->angle, &b->vx, &b->vy, &b->w, &b->friction, &b->restitution, &b->mass,
							&b->cx, &b->cy, &b->inertia };
		for ( int k = 0; k < 12; k++ )
		{
			*fields[k] = number( in, "body field" );
		}
		readShape( in, b );
	}
	fclose( in );
	return s;
}

static b2BodyId addBody( b2WorldId world, const Body* b )
{
	b2BodyDef bd = b2DefaultBodyDef();
	bd.type = b->type;
	bd.position = ( b2Pos ){ b->x, b->y };
	bd.rotation = b2MakeRot( b->angle );
	bd.linearVelocity = ( b2Vec2 ){ b->vx, b->vy };
	bd.angularVelocity = b->w;
	b2BodyId id = b2CreateBody( world, &bd );
	b2ShapeDef sd = b2DefaultShapeDef();
	sd.material.friction = b->friction;
	sd.material.restitution = b->restitution;
	const float* v = b->v;
	if ( strcmp( b->kind, "circle" ) == 0 )
	{
		b2Circle circle = { { v[0], v[1] }, v[2] };
		b2CreateCircleShape( id, &sd, &circle );
	}
	else if ( strcmp( b->kind, "polygon" ) == 0 )
	{
		b2Vec2 points[B2_MAX_POLYGON_VERTICES];
		for ( int k = 0; k < b->count / 2; k++ )
		{
			points[k] = ( b2Vec2 ){ v[2 * k], v[2 * k + 1] };
		}
		b2Hull hull = b2ComputeHull( points, b->count / 2 );
		if ( hull.count == 0 )
		{
			fail( "a polygon is not convex enough for b2ComputeHull", "" );
		}
		b2Polygon polygon = b2MakePolygon( &hull, 0.0f );
		b2CreatePolygonShape( id, &sd, &polygon );
	}
	else
	{
		b2ChainSegment segment = { { v[4], v[5] }, { { v[0], v[1] }, { v[2], v[3] } }, { v[6], v[7] }, 0 };
		b2CreateChainSegmentShape( id, &sd, &segment );
	}
	if ( b->type == b2_dynamicBody )
	{
		b2MassData mass = { b->mass, { b->cx, b->cy }, b->inertia };
		b2Body_SetMassData( id, mass );
	}
	return id;
}

static b2WorldId build( const Scene* s, b2BodyId* ids, int sleep )
{
	b2WorldDef wd = b2DefaultWorldDef();
	wd.gravity = ( b2Vec2 ){ 0.0f, -10.0f };
	wd.enableSleep = sleep;
	wd.workerCount = 1;
	b2WorldId world = b2CreateWorld( &wd );
	for ( int i = 0; i < s->count; i++ )
	{
		ids[i] = addBody( world, s->bodies + i );
	}
	return world;
}

static void poses( const Scene* s, const b2BodyId* ids, double* out )
{
	for ( int i = 0; i < s->count; i++ )
	{
		b2Pos p = b2Body_GetPosition( ids[i] );
		out[3 * i] = p.x;
		out[3 * i + 1] = p.y;
		out[3 * i + 2] = b2Rot_GetAngle( b2Body_GetRotation( ids[i] ) );
	}
}

static double cpuSeconds( void )
{
	struct timespec t;
	clock_gettime( CLOCK_THREAD_CPUTIME_ID, &t );
	return t.tv_sec + t.tv_nsec * 1e-9;
}

// One run of a freshly built world: its CPU seconds; it must end on `expected` poses.
static double runOnce( const Scene* s, b2BodyId* ids, int sleep, const double* expected, double* scratch )
{
	b2WorldId world = build( s, ids, sleep );
	double start = cpuSeconds();
	for ( int u = 0; u < s->updates; u++ )
	{
		b2World_Step( world, STEP, SUBSTEPS );
	}
	double seconds = cpuSeconds() - start;
	poses( s, ids, scratch );
	b2DestroyWorld( world );
	if ( memcmp( scratch, expected, sizeof( double ) * 3 * s->count ) != 0 )
	{
		fail( "not repeatable: a run ended on other poses than the first on scene ", s->name );
	}
	return seconds;
}

static int compareDoubles( const void* a, const void* b )
{
	double x = *(const double*)a, y = *(const double*)b;
	return ( x > y ) - ( x < y );
}

int main( int argc, char** argv )
{
	if ( argc != 4 || ( strcmp( argv[2], "on" ) != 0 && strcmp( argv[2], "off" ) != 0 ) )
	{
		fail( "usage: box2d-driver <scene.txt> <on|off> <poses.bin>", "" );
	}
	Scene s = readScene( argv[1] );
	int sleep = strcmp( argv[2], "on" ) == 0;
	FILE* out = fopen( argv[3], "wb" );
	if ( out == NULL )
	{
		fail( "cannot write ", argv[3] );
	}
	b2BodyId* ids = calloc( s.count, sizeof( b2BodyId ) );
	double* first = calloc( 3 * s.count, sizeof( double ) );
	double* scratch = calloc( 3 * s.count, sizeof( double ) );
	b2WorldId world = build( &s, ids, sleep );
	int header[2] = { s.count, s.updates };
	fwrite( header, sizeof( int ), 2, out );
	for ( int i = 0; i < s.count; i++ )
	{
		double mass = b2Body_GetMass( ids[i] );
		fwrite( &mass, sizeof( double ), 1, out );
	}
	int asleepAt = -1;
	for ( int u = 0; u < s.updates; u++ )
	{
		b2World_Step( world, STEP, SUBSTEPS );
		poses( &s, ids, first );
		fwrite( first, sizeof( double ), 3 * s.count, out );
		if ( asleepAt < 0 && b2World_GetAwakeBodyCount( world ) == 0 )
		{
			asleepAt = u + 1;
		}
	}
	b2DestroyWorld( world );
	if ( fclose( out ) != 0 )
	{
		fail( "cannot write ", argv[3] );
	}
	for ( int r = 0; r < WARMUP_RUNS; r++ )
	{
		runOnce( &s, ids, sleep, first, scratch );
	}
	double seconds[TIMED_RUNS];
	for ( int r = 0; r < TIMED_RUNS; r++ )
	{
		seconds[r] = runOnce( &s, ids, sleep, first, scratch );
	}
	qsort( seconds, TIMED_RUNS, sizeof( double ), compareDoubles );
	printf( "box2d scene=%s sleep=%s us_per_update=%.1f asleep_at=%d\n", s.name, argv[2],
			seconds[TIMED_RUNS / 2] * 1e6 / s.updates, asleepAt );
	return 0;
}
